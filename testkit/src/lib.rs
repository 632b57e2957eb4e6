//! One rule for tests that need something outside the repository: PostgreSQL, an S3 endpoint
//! (`moto_server`), a Vulkan adapter (lavapipe will do), the VGG weights or the shared photos.
//!
//! Where one is missing, the test calls [`unavailable`] and returns. On a laptop that prints
//! `skipped: <why>` and the test passes; where the requirement is *demanded* it panics, so CI
//! cannot pass by skipping. A requirement is demanded when
//!
//! - `CI` is `true` or `1` (any case): every requirement, or
//! - `SWATCH_REQUIRE` lists it: comma-separated names from [`Need::name`]
//!   (`postgres,s3,vulkan,weights,photos,gltf-validator,materialx,browser`), or `all`, or
//! - for [`Need::Vulkan`], `SWATCH_REQUIRE_GPU=1` (the older switch of the GPU tests).
//!
//! An unknown name in `SWATCH_REQUIRE` is itself a failure, so a typo cannot turn a
//! requirement off.
//!
//! ```no_run
//! use swatch_testkit::{Need, unavailable};
//!
//! let Ok(weights) = std::env::var("SWATCH_VGG_WEIGHTS") else {
//!     unavailable(Need::Weights, "SWATCH_VGG_WEIGHTS is unset (run scripts/test.sh)");
//!     return;
//! };
//! # let _ = weights;
//! ```
#![deny(missing_docs)]

use std::fmt;

/// Something a test needs from outside the repository.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Need {
    /// A PostgreSQL server (the tests' admin URL, `SWATCH_TEST_POSTGRES_URL`).
    Postgres,
    /// An S3 endpoint: `moto_server` on the `PATH`, and a store built with the `s3` feature.
    S3,
    /// A wgpu adapter; Mesa's lavapipe (`mesa-vulkan-drivers`) counts.
    Vulkan,
    /// The VGG weights file named by `SWATCH_VGG_WEIGHTS`.
    Weights,
    /// The shared photos (`../shared/photos`).
    Photos,
    /// The glTF validator (npm `gltf-validator`, installed under `tools/validators`).
    GltfValidator,
    /// The MaterialX Python package (`materialx` from PyPI).
    Materialx,
    /// Headless Chromium (`/usr/bin/chromium`) and `playwright-core` for the browser test.
    Browser,
}

impl Need {
    /// Every requirement, in the order `SWATCH_REQUIRE` documents them.
    pub const ALL: [Need; 8] = [
        Need::Postgres,
        Need::S3,
        Need::Vulkan,
        Need::Weights,
        Need::Photos,
        Need::GltfValidator,
        Need::Materialx,
        Need::Browser,
    ];

    /// Its name in `SWATCH_REQUIRE`.
    pub fn name(self) -> &'static str {
        match self {
            Need::Postgres => "postgres",
            Need::S3 => "s3",
            Need::Vulkan => "vulkan",
            Need::Weights => "weights",
            Need::Photos => "photos",
            Need::GltfValidator => "gltf-validator",
            Need::Materialx => "materialx",
            Need::Browser => "browser",
        }
    }

    /// The requirement called `name` (case-insensitive), if any.
    pub fn from_name(name: &str) -> Option<Need> {
        Need::ALL
            .into_iter()
            .find(|n| n.name().eq_ignore_ascii_case(name.trim()))
    }
}

impl fmt::Display for Need {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The environment variables that decide, as read (`None`: unset).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Settings<'a> {
    /// `CI`.
    pub ci: Option<&'a str>,
    /// `SWATCH_REQUIRE`.
    pub require: Option<&'a str>,
    /// `SWATCH_REQUIRE_GPU`.
    pub require_gpu: Option<&'a str>,
}

/// Whether `settings` demand `need`, and which setting does (for the failure message); an
/// error names an unknown entry of `SWATCH_REQUIRE`. Pure, so it is tested without touching
/// the process environment.
pub fn demanded_by(need: Need, settings: Settings<'_>) -> Result<Option<String>, String> {
    let mut by = None;
    if let Some(list) = settings.require {
        for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            let hit = if item.eq_ignore_ascii_case("all") {
                true
            } else {
                match Need::from_name(item) {
                    Some(n) => n == need,
                    None => {
                        let known: Vec<&str> = Need::ALL.iter().map(|n| n.name()).collect();
                        return Err(format!(
                            "SWATCH_REQUIRE={list:?} names `{item}`, which is none of {}, all",
                            known.join(", ")
                        ));
                    }
                }
            };
            if hit && by.is_none() {
                by = Some(format!("SWATCH_REQUIRE={list}"));
            }
        }
    }
    if by.is_none()
        && let Some(ci) = settings.ci
        && (ci.trim().eq_ignore_ascii_case("true") || ci.trim() == "1")
    {
        by = Some(format!("CI={ci}"));
    }
    if by.is_none() && need == Need::Vulkan && settings.require_gpu.map(str::trim) == Some("1") {
        by = Some("SWATCH_REQUIRE_GPU=1".into());
    }
    Ok(by)
}

/// Which setting of this process's environment demands `need`, if one does; panics on an
/// unknown name in `SWATCH_REQUIRE`.
#[track_caller]
pub fn demanded(need: Need) -> Option<String> {
    let env = Env::read();
    match demanded_by(need, env.settings()) {
        Ok(by) => by,
        Err(e) => panic!("{e}"),
    }
}

/// Reports that `need` is missing, `why` saying what was tried: panics with that reason where
/// the requirement is demanded (see the crate docs), otherwise prints `skipped: <why>` and
/// returns so the caller can return too.
#[track_caller]
pub fn unavailable(need: Need, why: impl fmt::Display) {
    report(need, &why, Env::read().settings());
}

/// This process's `CI`, `SWATCH_REQUIRE` and `SWATCH_REQUIRE_GPU`.
struct Env {
    ci: Option<String>,
    require: Option<String>,
    require_gpu: Option<String>,
}

impl Env {
    fn read() -> Env {
        Env {
            ci: std::env::var("CI").ok(),
            require: std::env::var("SWATCH_REQUIRE").ok(),
            require_gpu: std::env::var("SWATCH_REQUIRE_GPU").ok(),
        }
    }

    fn settings(&self) -> Settings<'_> {
        Settings {
            ci: self.ci.as_deref(),
            require: self.require.as_deref(),
            require_gpu: self.require_gpu.as_deref(),
        }
    }
}

/// [`unavailable`] under `settings`.
#[track_caller]
fn report(need: Need, why: &dyn fmt::Display, settings: Settings<'_>) {
    match demanded_by(need, settings) {
        Ok(None) => println!("skipped: {why}"),
        Ok(Some(by)) => panic!("{}", failure(need, why, &by)),
        Err(e) => panic!("{e}"),
    }
}

/// The panic message of a demanded `need` (demanded by the setting `by`).
fn failure(need: Need, why: &dyn fmt::Display, by: &str) -> String {
    format!(
        "required `{need}` is unavailable ({by}): {why}; provide it, or leave `{need}` out of \
         SWATCH_REQUIRE (with CI unset) to let the test skip"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn demands(need: Need, ci: Option<&str>, require: Option<&str>) -> bool {
        let s = Settings {
            ci,
            require,
            require_gpu: None,
        };
        demanded_by(need, s).unwrap().is_some()
    }

    #[test]
    fn nothing_set_demands_nothing() {
        for n in Need::ALL {
            assert!(!demands(n, None, None), "{n}");
            assert!(!demands(n, None, Some("")), "{n}");
        }
    }

    #[test]
    fn ci_true_or_1_demands_everything_and_other_values_nothing() {
        for ci in ["true", "TRUE", "True", "1", " true "] {
            for n in Need::ALL {
                assert!(demands(n, Some(ci), None), "CI={ci:?} {n}");
            }
        }
        for ci in ["", "false", "0", "no"] {
            for n in Need::ALL {
                assert!(!demands(n, Some(ci), None), "CI={ci:?} {n}");
            }
        }
    }

    #[test]
    fn swatch_require_demands_exactly_what_it_lists() {
        let list = "postgres, s3";
        for n in Need::ALL {
            let want = matches!(n, Need::Postgres | Need::S3);
            assert_eq!(demands(n, None, Some(list)), want, "{n}");
        }
        assert!(demands(Need::Vulkan, None, Some("VULKAN,")));
        let every = "postgres,s3,vulkan,weights,photos,gltf-validator,materialx,browser";
        for n in Need::ALL {
            assert!(demands(n, None, Some(every)), "{n}");
            assert!(demands(n, None, Some("all")), "{n}");
            assert!(demands(n, Some("false"), Some("All")), "{n}");
        }
    }

    #[test]
    fn an_unknown_name_in_swatch_require_is_an_error_not_a_skip() {
        let s = Settings {
            require: Some("postgres,postgress"),
            ..Settings::default()
        };
        let err = demanded_by(Need::Photos, s).unwrap_err();
        assert!(err.contains("`postgress`"), "{err}");
        assert!(
            err.contains("postgres, s3, vulkan, weights, photos"),
            "{err}"
        );
    }

    #[test]
    fn the_old_gpu_switch_demands_vulkan_only() {
        let s = Settings {
            require_gpu: Some("1"),
            ..Settings::default()
        };
        assert_eq!(
            demanded_by(Need::Vulkan, s).unwrap().as_deref(),
            Some("SWATCH_REQUIRE_GPU=1")
        );
        assert_eq!(demanded_by(Need::Postgres, s).unwrap(), None);
        let off = Settings {
            require_gpu: Some("0"),
            ..Settings::default()
        };
        assert_eq!(demanded_by(Need::Vulkan, off).unwrap(), None);
    }

    #[test]
    fn the_failure_names_the_need_the_setting_and_the_reason() {
        let s = Settings {
            ci: Some("true"),
            require: Some("weights"),
            require_gpu: None,
        };
        // SWATCH_REQUIRE is named first when it lists the need, CI otherwise.
        let by = demanded_by(Need::Weights, s).unwrap();
        assert_eq!(by.as_deref(), Some("SWATCH_REQUIRE=weights"));
        let by_ci = demanded_by(Need::Postgres, s).unwrap();
        assert_eq!(by_ci.as_deref(), Some("CI=true"));
        let err = failure(Need::Postgres, &"nothing listens on :1", &by_ci.unwrap());
        assert!(
            err.starts_with("required `postgres` is unavailable (CI=true): nothing listens on :1"),
            "{err}"
        );
    }

    #[test]
    #[should_panic(
        expected = "required `weights` is unavailable (SWATCH_REQUIRE=postgres,weights)"
    )]
    fn a_demanded_need_panics() {
        let s = Settings {
            require: Some("postgres,weights"),
            ..Settings::default()
        };
        report(
            Need::Weights,
            &"SWATCH_VGG_WEIGHTS=/nowhere is not a file",
            s,
        );
    }

    #[test]
    #[should_panic(expected = "required `postgres` is unavailable (CI=1)")]
    fn ci_makes_a_missing_service_panic() {
        let s = Settings {
            ci: Some("1"),
            ..Settings::default()
        };
        report(Need::Postgres, &"PostgreSQL not reachable", s);
    }

    #[test]
    #[should_panic(expected = "names `vulcan`")]
    fn a_typo_in_swatch_require_panics_even_for_another_need() {
        let s = Settings {
            require: Some("vulcan"),
            ..Settings::default()
        };
        report(Need::Postgres, &"PostgreSQL not reachable", s);
    }

    #[test]
    fn a_need_not_demanded_only_skips() {
        let s = Settings {
            ci: Some("false"),
            require: Some("postgres"),
            require_gpu: None,
        };
        report(Need::Photos, &"no photos under /x", s);
    }

    #[test]
    fn names_round_trip() {
        for n in Need::ALL {
            assert_eq!(Need::from_name(n.name()), Some(n));
            assert_eq!(n.to_string(), n.name());
        }
        assert_eq!(Need::from_name("gpu"), None);
    }
}
