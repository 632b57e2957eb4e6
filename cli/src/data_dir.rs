//! Where Swatch keeps its files: `$SWATCH_DATA_DIR`, else `$XDG_DATA_HOME/swatch`, else
//! `~/.local/share/swatch`.

use std::path::PathBuf;

/// The data directory (not created here).
pub fn data_dir() -> PathBuf {
    if let Some(d) = std::env::var_os("SWATCH_DATA_DIR") {
        return PathBuf::from(d);
    }
    if let Some(d) = std::env::var_os("XDG_DATA_HOME") {
        return PathBuf::from(d).join("swatch");
    }
    let home = std::env::var_os("HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("."));
    home.join(".local/share/swatch")
}

/// The default VGG weights file.
pub fn default_weights() -> PathBuf {
    data_dir().join("weights").join("vgg16-hed.safetensors")
}
