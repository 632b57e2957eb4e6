//! `swatch-server`: serve the API, or `swatch-server keys create --tenant NAME`.

use anyhow::Context;
use clap::Parser;
use swatch_server::Application;
use swatch_server::config::{Cli, Command, KeysCommand};
use swatch_store::Store;

#[tokio::main]
async fn main() -> anyhow::Result<()> {
    swatch_service::init_logging();
    let cli = Cli::parse();
    if let Some(Command::Keys {
        action: KeysCommand::Create { tenant },
    }) = &cli.command
    {
        let store = Store::open(&cli.serve.database_url())
            .await
            .context("opening the database")?;
        let key = store.create_key(tenant).await.context("creating the key")?;
        println!("{}", key.key);
        return Ok(());
    }

    let app = Application::build(cli.serve.settings())
        .await
        .context("starting the server")?;
    // The first stdout line, so that scripts and tests can find the port.
    println!("listening on {}", app.addr());
    if let Some(key) = app.dev_key() {
        println!("development API key (shown once): {key}");
    }
    let token = app.shutdown_token();
    tokio::spawn(async move {
        swatch_service::shutdown_signal().await;
        tracing::info!("shutdown requested; finishing in-flight requests");
        token.cancel();
    });
    app.run_until_stopped().await.context("serving")
}
