//! Where Swatch keeps its files: `$SWATCH_DATA_DIR`, else `$XDG_DATA_HOME/swatch`, else
//! `~/.local/share/swatch`. Shared by the CLI, the server and the workers so that they agree.

use std::path::PathBuf;

/// The data directory (not created here).
pub fn data_dir() -> PathBuf {
    if let Some(d) = std::env::var_os("SWATCH_DATA_DIR").filter(|d| !d.is_empty()) {
        return PathBuf::from(d);
    }
    if let Some(d) = std::env::var_os("XDG_DATA_HOME").filter(|d| !d.is_empty()) {
        return PathBuf::from(d).join("swatch");
    }
    let home = std::env::var_os("HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("."));
    home.join(".local/share/swatch")
}

/// The default VGG weights file (`weights/vgg16-hed.safetensors` in the data directory).
pub fn default_weights() -> PathBuf {
    data_dir().join("weights").join("vgg16-hed.safetensors")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_weights_file_lives_under_the_data_directory() {
        let w = default_weights();
        assert!(w.starts_with(data_dir()));
        assert!(w.ends_with("weights/vgg16-hed.safetensors"));
    }
}
