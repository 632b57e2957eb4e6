//! One module per subcommand.

pub mod capture;
pub mod edit;
pub mod export;
pub mod patterns;
pub mod render;
pub mod weights;
