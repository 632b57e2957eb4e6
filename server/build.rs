//! Rebuilds the server when the web bundle changes: `include_dir!` (a proc macro) cannot tell
//! cargo which files it read, so without this a new `web/dist` would not be embedded.

fn main() {
    println!("cargo::rerun-if-changed=../web/dist");
}
