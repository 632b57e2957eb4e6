//! One module per subcommand.

pub mod capture;
pub mod patterns;
pub mod render;
pub mod weights;
