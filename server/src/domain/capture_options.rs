//! The `options` part of a capture submission, validated: class, patterns (`"auto"`, the
//! default, `"class"`, a list of [`PatternView`] objects or a `--patterns` string),
//! schedule, resolution, iterations and seed.

use serde::Deserialize;
use swatch_core::limits::{self, LimitError, MAX_PATTERNS};
use swatch_core::patterns::{self, MaterialClass, PatternChoice, PatternSpec};
use swatch_core::schedule::{ScheduleKind, UnknownSchedule};

use super::PatternView;

/// Largest `options` part, in bytes.
pub const MAX_OPTIONS_BYTES: usize = 64 * 1024;
/// Default class when none is given (as the CLI).
pub const DEFAULT_CLASS: MaterialClass = MaterialClass::Wood;
/// Default optimisation resolution (as the CLI).
pub const DEFAULT_RESOLUTION: u32 = limits::DEFAULT_RESOLUTION;
/// Default iterations (SPEC: 2000 for a capture).
pub const DEFAULT_ITERATIONS: u32 = limits::DEFAULT_ITERATIONS;

/// Validated capture options.
#[derive(Debug, Clone, PartialEq)]
pub struct CaptureOptions {
    /// The material class.
    pub class: MaterialClass,
    /// How the input maps are chosen (the class defaults unless asked otherwise).
    pub patterns: PatternChoice,
    /// How the iterations are spread over resolutions (`paper` unless asked otherwise).
    pub schedule: ScheduleKind,
    /// Optimisation resolution R0.
    pub resolution: u32,
    /// Adam iterations.
    pub iterations: u32,
    /// Seed of the initialisation and the default noises.
    pub seed: u64,
}

/// Why the options were refused (answered 422).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OptionsError {
    /// Not JSON, or fields of the wrong type.
    #[error("options are not valid JSON of the expected shape: {0}")]
    Json(String),
    /// Too large.
    #[error("the options part exceeds {MAX_OPTIONS_BYTES} bytes")]
    TooLarge,
    /// Unknown class.
    #[error(transparent)]
    Class(#[from] patterns::UnknownClass),
    /// Resolution or iterations outside [`swatch_core::limits`].
    #[error(transparent)]
    Limit(#[from] LimitError),
    /// The pattern list is not valid.
    #[error("patterns: {0}")]
    Patterns(String),
    /// No such schedule.
    #[error(transparent)]
    Schedule(#[from] UnknownSchedule),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    class: Option<String>,
    patterns: Option<serde_json::Value>,
    schedule: Option<String>,
    resolution: Option<u32>,
    iterations: Option<u32>,
    seed: Option<u64>,
}

impl CaptureOptions {
    /// Parses and checks the `options` part (empty means every default).
    pub fn parse(bytes: &[u8]) -> Result<Self, OptionsError> {
        if bytes.len() > MAX_OPTIONS_BYTES {
            return Err(OptionsError::TooLarge);
        }
        let raw: Raw = if bytes.iter().all(u8::is_ascii_whitespace) {
            Raw {
                class: None,
                patterns: None,
                schedule: None,
                resolution: None,
                iterations: None,
                seed: None,
            }
        } else {
            serde_json::from_slice(bytes).map_err(|e| OptionsError::Json(e.to_string()))?
        };
        let class = match raw.class {
            None => DEFAULT_CLASS,
            Some(c) => c.parse()?,
        };
        let resolution = raw.resolution.unwrap_or(DEFAULT_RESOLUTION);
        limits::check_resolution(resolution)?;
        let iterations = raw.iterations.unwrap_or(DEFAULT_ITERATIONS);
        limits::check_iterations(iterations)?;
        let patterns = match raw.patterns {
            None | Some(serde_json::Value::Null) => PatternChoice::default(),
            Some(v) => parse_patterns(v)?,
        };
        let schedule = match raw.schedule {
            None => ScheduleKind::default(),
            Some(s) => s.parse()?,
        };
        Ok(Self {
            class,
            patterns,
            schedule,
            resolution,
            iterations,
            seed: raw.seed.unwrap_or(0),
        })
    }

    /// The choice in canonical syntax (what the job payload carries): `auto`, `class` or a
    /// `--patterns` list.
    pub fn pattern_list(&self) -> String {
        self.patterns.format()
    }

    /// The SHA-256 digests of the user images the patterns refer to, in order, deduplicated.
    pub fn image_digests(&self) -> Vec<[u8; 32]> {
        patterns::image_digests(self.patterns.explicit().unwrap_or_default())
    }
}

/// `"auto"`, `"class"`, a `--patterns` string, or an array of pattern objects.
fn parse_patterns(v: serde_json::Value) -> Result<PatternChoice, OptionsError> {
    let bad = |s: String| OptionsError::Patterns(s);
    match v {
        serde_json::Value::String(s) => PatternChoice::parse(&s).map_err(|e| bad(e.to_string())),
        serde_json::Value::Array(items) => {
            if items.is_empty() || items.len() > MAX_PATTERNS {
                return Err(bad(format!(
                    "a pattern list needs 1..={MAX_PATTERNS} items, got {}",
                    items.len()
                )));
            }
            items
                .into_iter()
                .enumerate()
                .map(|(i, item)| {
                    let view: PatternView = serde_json::from_value(item)
                        .map_err(|e| bad(format!("item {}: {e}", i + 1)))?;
                    view.to_spec(i as u64)
                        .map_err(|e| bad(format!("item {}: {e}", i + 1)))
                })
                .collect::<Result<Vec<PatternSpec>, _>>()
                .map(PatternChoice::Explicit)
        }
        _ => Err(bad(
            "must be a pattern list string or an array of pattern objects".into(),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(json: &str) -> Result<CaptureOptions, OptionsError> {
        CaptureOptions::parse(json.as_bytes())
    }

    #[test]
    fn empty_options_take_the_cli_defaults() {
        let o = parse("").unwrap();
        assert_eq!(o.class, MaterialClass::Wood);
        assert_eq!((o.resolution, o.iterations, o.seed), (256, 2000, 0));
        assert_eq!(o.patterns, PatternChoice::Auto);
        assert_eq!(o.pattern_list(), "auto");
    }

    #[test]
    fn the_race_and_the_class_defaults_are_asked_for_by_name() {
        for (json, want) in [
            (r#"{"patterns":"auto"}"#, PatternChoice::Auto),
            (r#"{"patterns":"class"}"#, PatternChoice::Class),
            (r#"{"patterns":null}"#, PatternChoice::Auto),
        ] {
            let o = parse(json).unwrap();
            assert_eq!(o.patterns, want, "{json}");
            assert_eq!(PatternChoice::parse(&o.pattern_list()).unwrap(), want);
            assert!(o.image_digests().is_empty());
        }
    }

    #[test]
    fn small_jobs_are_accepted() {
        let o = parse(r#"{"class":"stone","resolution":64,"iterations":20,"seed":7}"#).unwrap();
        assert_eq!((o.resolution, o.iterations, o.seed), (64, 20, 7));
    }

    #[test]
    fn absurd_numbers_and_unknown_names_are_refused() {
        for bad in [
            r#"{"resolution":100}"#,
            r#"{"resolution":32}"#,
            r#"{"resolution":2048}"#,
            r#"{"iterations":0}"#,
            r#"{"iterations":10001}"#,
            r#"{"class":"cheese"}"#,
            r#"{"colour":"red"}"#,
            r#"{"resolution":-1}"#,
            r#"{"patterns":42}"#,
            r#"{"patterns":[]}"#,
            r#"{"patterns":"plaid"}"#,
            r#"{"patterns":[{"kind":"fbm","params":{"octaves":99}}]}"#,
            "not json",
        ] {
            assert!(parse(bad).is_err(), "{bad} was accepted");
        }
    }

    #[test]
    fn pattern_objects_and_strings_give_the_same_specs() {
        let a = parse(
            r#"{"patterns":[{"kind":"fbm","params":{"octaves":3},"seed":5},{"kind":"bricks"}]}"#,
        )
        .unwrap();
        let b = parse(r#"{"patterns":"fbm:octaves=3,seed=5;bricks"}"#).unwrap();
        assert_eq!(a.patterns, b.patterns);
        let list = a.pattern_list();
        assert_eq!(
            PatternChoice::Explicit(patterns::parse_list(&list).unwrap()),
            a.patterns
        );
    }

    #[test]
    fn image_patterns_are_reported_once_each() {
        let sha = "ab".repeat(32);
        let o = parse(&format!(
            r#"{{"patterns":"image:sha256={sha};fbm;image:sha256={sha}"}}"#
        ))
        .unwrap();
        assert_eq!(o.image_digests(), vec![[0xab; 32]]);
    }
}
