//! Configuration: command-line flags with `SWATCH_*` environment overrides, resolved into
//! [`Settings`]. Defaults put a SQLite file and a storage folder under the data directory
//! (`$SWATCH_DATA_DIR`, else `$XDG_DATA_HOME/swatch`, else `~/.local/share/swatch`).

use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

use clap::builder::BoolishValueParser;
use swatch_store::StoreConfig;

/// Bounds and timings of the API; [`Limits::default`] is what the binary runs with.
#[derive(Debug, Clone)]
pub struct Limits {
    /// Largest capture upload (the whole multipart body), in bytes: 20 MiB.
    pub max_upload_bytes: usize,
    /// Largest imported material blob request body, in bytes.
    pub max_blob_bytes: usize,
    /// Every request but the event streams is answered within this (then 503).
    pub request_timeout: Duration,
    /// Largest map side rendered inside the request; larger sizes go through the queue.
    pub inline_render_max: u32,
    /// Renders (and photo decodes) running at once; the rest wait for a turn.
    pub cpu_concurrency: usize,
    /// How often an event stream looks at the job.
    pub events_poll: Duration,
    /// The `Retry-After` of a queued render (202).
    pub render_retry_after_secs: u64,
    /// Origins whose pages may call the API from a browser (`*` for any); none by default.
    pub cors_origins: Vec<String>,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_upload_bytes: swatch_core::limits::MAX_PHOTO_BYTES,
            max_blob_bytes: swatch_store::MAX_MATERIAL_BLOB_BYTES,
            request_timeout: Duration::from_secs(30),
            inline_render_max: 2048,
            cpu_concurrency: 2,
            events_poll: Duration::from_millis(500),
            render_retry_after_secs: 5,
            cors_origins: Vec::new(),
        }
    }
}

/// Room for multipart headers and the options part around an upload.
const ENVELOPE_BYTES: usize = 256 * 1024;

impl Limits {
    /// The bound of a capture request body: the upload limit plus room for the multipart
    /// envelope, so a photo of exactly the limit still fits (the photo itself is checked too).
    pub fn upload_body_bytes(&self) -> usize {
        self.max_upload_bytes + ENVELOPE_BYTES
    }

    /// The bound of a material import body (the blob itself is checked too).
    pub fn blob_body_bytes(&self) -> usize {
        self.max_blob_bytes + 1024
    }
}

/// Everything the server needs to start.
#[derive(Debug, Clone)]
pub struct Settings {
    /// Address to listen on (port 0 picks a free port).
    pub listen: SocketAddr,
    /// `sqlite:...`, a file path or `postgres://...`.
    pub database_url: String,
    /// A folder, `file:///...`, `s3://bucket[/prefix]` or `memory://`.
    pub storage: String,
    /// Whether to run a worker inside the server process.
    pub worker: bool,
    /// VGG weights for the in-process worker (its default when `None`).
    pub weights: Option<PathBuf>,
    /// Queue limits and pool settings.
    pub store: StoreConfig,
    /// API bounds.
    pub limits: Limits,
    /// How signed URLs are made.
    pub signing: SigningSettings,
}

/// The signing key and lifetime of signed URLs (see [`crate::signing`]).
#[derive(Clone, Default)]
pub struct SigningSettings {
    /// The shared key; `None` makes a random one per process (fine for one embedded server).
    pub key: Option<String>,
    /// How long a signed URL lives.
    pub ttl: Option<Duration>,
}

impl std::fmt::Debug for SigningSettings {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SigningSettings")
            .field("key", &self.key.as_ref().map(|_| "<redacted>"))
            .field("ttl", &self.ttl)
            .finish()
    }
}

impl SigningSettings {
    /// The signer these settings describe.
    pub fn signer(&self) -> Result<crate::signing::Signer, crate::signing::WeakKey> {
        let ttl = self.ttl.unwrap_or(crate::signing::DEFAULT_TTL);
        match &self.key {
            Some(key) => crate::signing::Signer::new(key.as_bytes(), ttl),
            None => Ok(crate::signing::Signer::ephemeral(ttl)),
        }
    }
}

/// The data directory shared with the CLI and the workers (see [`swatch_core::paths`]).
pub fn data_dir() -> PathBuf {
    swatch_core::paths::data_dir()
}

/// `swatch-server`: the Swatch HTTP API.
#[derive(Debug, clap::Parser)]
#[command(name = "swatch-server", version, about)]
pub struct Cli {
    /// A maintenance command instead of serving.
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Serving options.
    #[command(flatten)]
    pub serve: ServeArgs,
}

/// Maintenance commands.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Manage API keys.
    Keys {
        /// What to do.
        #[command(subcommand)]
        action: KeysCommand,
    },
}

/// `swatch-server keys ...`.
#[derive(Debug, clap::Subcommand)]
pub enum KeysCommand {
    /// Make a new API key for a tenant (created if missing) and print it once.
    Create {
        /// The tenant's name: letters, digits, '.', '_' or '-'.
        #[arg(long)]
        tenant: String,
    },
}

/// Flags of the server (most with a `SWATCH_*` environment override).
#[derive(Debug, clap::Args)]
pub struct ServeArgs {
    /// Address to listen on.
    #[arg(long, env = "SWATCH_LISTEN", default_value = "127.0.0.1:8080")]
    pub listen: SocketAddr,
    /// Database: a SQLite file path, `sqlite:...` or `postgres://...` (also `DATABASE_URL`).
    #[arg(long, env = "SWATCH_DATABASE_URL", global = true)]
    pub database_url: Option<String>,
    /// Object storage: a folder, `file:///...`, `s3://bucket[/prefix]` or `memory://`.
    #[arg(long, env = "SWATCH_STORAGE", global = true)]
    pub storage: Option<String>,
    /// Do not run the in-process worker (run `swatch-worker` processes instead).
    #[arg(long, env = "SWATCH_NO_WORKER", value_parser = BoolishValueParser::new(), default_value_t = false)]
    pub no_worker: bool,
    /// VGG weights (safetensors) for the in-process worker.
    #[arg(long, env = "SWATCH_WEIGHTS")]
    pub weights: Option<PathBuf>,
    /// Most queued or running jobs in the whole queue (then 503).
    #[arg(long, env = "SWATCH_MAX_QUEUE", default_value_t = 1000)]
    pub max_queue: u64,
    /// Most queued or running jobs of one tenant (then 429).
    #[arg(long, env = "SWATCH_MAX_TENANT_QUEUE", default_value_t = 200)]
    pub max_tenant_queue: u64,
    /// Request timeout in seconds (event streams excepted).
    #[arg(long, env = "SWATCH_REQUEST_TIMEOUT", default_value_t = 30)]
    pub request_timeout: u64,
    /// An origin whose pages may call the API from a browser, `scheme://host[:port]`, or `*`
    /// for any; repeat it or give a comma-separated list. None by default (no CORS headers).
    #[arg(long = "cors-origin", env = "SWATCH_CORS_ORIGINS", value_delimiter = ',', value_parser = cors_origin)]
    pub cors_origins: Vec<String>,
    /// The key of signed URLs (at least 32 bytes), shared by every server of a deployment.
    /// Without it each process makes a random one, so its URLs fail on other servers and
    /// after a restart.
    #[arg(long, env = "SWATCH_SIGNING_KEY", hide_env_values = true)]
    pub signing_key: Option<String>,
    /// Lifetime of signed URLs in seconds (at most a day).
    #[arg(long, env = "SWATCH_SIGNED_URL_TTL", default_value_t = 900, value_parser = clap::value_parser!(u64).range(1..=86400))]
    pub signed_url_ttl: u64,
}

/// One `--cors-origin` value, checked.
fn cors_origin(s: &str) -> Result<String, crate::cors::BadOrigin> {
    let mut list = crate::cors::parse_origins(&[s.to_owned()])?;
    Ok(list.pop().unwrap_or_default())
}

impl ServeArgs {
    /// The database URL: the flag, else `DATABASE_URL`, else `swatch.db` in the data directory.
    pub fn database_url(&self) -> String {
        self.database_url
            .clone()
            .or_else(|| std::env::var("DATABASE_URL").ok().filter(|u| !u.is_empty()))
            .unwrap_or_else(|| data_dir().join("swatch.db").display().to_string())
    }

    /// The storage URL: the flag, else the `objects` folder in the data directory.
    pub fn storage(&self) -> String {
        self.storage
            .clone()
            .unwrap_or_else(|| data_dir().join("objects").display().to_string())
    }

    /// The resolved settings.
    pub fn settings(&self) -> Settings {
        Settings {
            listen: self.listen,
            database_url: self.database_url(),
            storage: self.storage(),
            worker: !self.no_worker,
            weights: self.weights.clone(),
            store: StoreConfig {
                max_queue_len: self.max_queue.max(1),
                max_tenant_queue_len: self.max_tenant_queue.max(1),
                ..StoreConfig::default()
            },
            limits: Limits {
                request_timeout: Duration::from_secs(self.request_timeout.clamp(1, 3600)),
                cors_origins: self
                    .cors_origins
                    .iter()
                    .filter(|o| !o.is_empty())
                    .cloned()
                    .collect(),
                ..Limits::default()
            },
            signing: SigningSettings {
                key: self.signing_key.clone().filter(|k| !k.is_empty()),
                ttl: Some(Duration::from_secs(self.signed_url_ttl)),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[test]
    fn flags_override_the_defaults() {
        let cli = Cli::try_parse_from([
            "swatch-server",
            "--listen",
            "127.0.0.1:0",
            "--database-url",
            "sqlite::memory:",
            "--storage",
            "memory://",
            "--no-worker",
        ])
        .unwrap();
        let s = cli.serve.settings();
        assert_eq!(s.listen.port(), 0);
        assert_eq!(s.database_url, "sqlite::memory:");
        assert_eq!(s.storage, "memory://");
        assert!(!s.worker);
    }

    #[test]
    fn keys_create_takes_a_tenant_and_the_global_database_flag() {
        let cli = Cli::try_parse_from([
            "swatch-server",
            "keys",
            "create",
            "--tenant",
            "acme",
            "--database-url",
            "x.db",
        ])
        .unwrap();
        assert!(matches!(
            cli.command,
            Some(Command::Keys { action: KeysCommand::Create { ref tenant } }) if tenant == "acme"
        ));
        assert_eq!(cli.serve.database_url(), "x.db");
    }

    #[test]
    fn a_bad_listen_address_is_refused() {
        assert!(Cli::try_parse_from(["swatch-server", "--listen", "nowhere"]).is_err());
    }
}
