//! The `--patterns` list syntax (documented in the module doc of [`crate::patterns`]).

use super::error::PatternError;
use super::generate::{MAX_PATTERNS, validate};
use super::image_input::{hex, parse_hex};
use super::spec::{PatternKind, PatternSpec};

/// Longest list text accepted, so a hostile string cannot make us do unbounded work.
const MAX_LIST_LEN: usize = 16 * 1024;

/// Parses a `;`-separated pattern list such as `fbm:octaves=5,seed=3;bricks:rows=8`.
pub fn parse_list(s: &str) -> Result<Vec<PatternSpec>, PatternError> {
    if s.len() > MAX_LIST_LEN {
        return Err(PatternError::Parse {
            index: 0,
            item: format!("{}…", s.chars().take(32).collect::<String>()),
            reason: format!("list is longer than {MAX_LIST_LEN} bytes"),
        });
    }
    if s.trim().is_empty() {
        return Err(PatternError::Count {
            count: 0,
            max: MAX_PATTERNS,
        });
    }
    let items: Vec<&str> = s.split(';').collect();
    if items.len() > MAX_PATTERNS {
        return Err(PatternError::Count {
            count: items.len(),
            max: MAX_PATTERNS,
        });
    }
    items
        .iter()
        .enumerate()
        .map(|(i, item)| {
            parse_item(item.trim(), i as u64).map_err(|reason| PatternError::Parse {
                index: i + 1,
                item: item.trim().to_string(),
                reason,
            })
        })
        .collect()
}

/// Parses one item; `position` (0-based) is the default seed.
fn parse_item(item: &str, position: u64) -> Result<PatternSpec, String> {
    let (name, pairs) = split_item(item)?;
    build_spec(name, &pairs, None, position)
}

/// The `key=value` pairs of an item, in order.
pub(super) type Pairs<'a> = Vec<(&'a str, &'a str)>;

/// An item's kind name and its `key=value` pairs, syntax checked (no key twice).
pub(super) fn split_item(item: &str) -> Result<(&str, Pairs<'_>), String> {
    if item.is_empty() {
        return Err("empty item".into());
    }
    let (name, rest) = match item.split_once(':') {
        Some((n, r)) => (n.trim(), Some(r)),
        None => (item, None),
    };
    let mut pairs: Pairs = Vec::new();
    if let Some(rest) = rest {
        for pair in rest.split(',') {
            let pair = pair.trim();
            let (k, v) = pair
                .split_once('=')
                .ok_or_else(|| format!("expected key=value, got `{pair}`"))?;
            let (k, v) = (k.trim(), v.trim());
            if k.is_empty() || v.is_empty() {
                return Err(format!("expected key=value, got `{pair}`"));
            }
            if pairs.iter().any(|(seen, _)| *seen == k) {
                return Err(format!("`{k}` is given twice"));
            }
            pairs.push((k, v));
        }
    }
    Ok((name, pairs))
}

/// The spec `name` with `pairs` applied over `base` (its parameters and seed, when it is of
/// the same kind) or over the kind's defaults with seed `default_seed`; ranges checked.
pub(super) fn build_spec(
    name: &str,
    pairs: &[(&str, &str)],
    base: Option<&PatternSpec>,
    default_seed: u64,
) -> Result<PatternSpec, String> {
    if name == "image" {
        return parse_image(pairs);
    }
    let kind = PatternKind::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = PatternKind::ALL.iter().map(|k| k.name()).collect();
        format!("unknown kind `{name}` (known: {}, image)", names.join(", "))
    })?;
    let (mut params, mut seed) = match base {
        Some(PatternSpec::Procedural {
            kind: k,
            params,
            seed,
        }) if *k == kind => (params.clone(), *seed),
        _ => (kind.default_params(), default_seed),
    };
    for &(k, v) in pairs {
        if k == "seed" {
            seed = v
                .parse::<u64>()
                .map_err(|_| format!("seed `{v}` is not a whole number 0..=2^64-1"))?;
            continue;
        }
        let i = kind.param_index(k).ok_or_else(|| {
            let names: Vec<&str> = kind.params().iter().map(|p| p.name).collect();
            format!(
                "{} has no parameter `{k}` (known: {}, seed)",
                kind.name(),
                names.join(", ")
            )
        })?;
        params[i] = v
            .parse::<f32>()
            .map_err(|_| format!("`{k}` value `{v}` is not a number"))?;
    }
    validate(kind, &params).map_err(|e| e.to_string())?;
    Ok(PatternSpec::Procedural { kind, params, seed })
}

/// Parses the keys of an `image:` item.
fn parse_image(pairs: &[(&str, &str)]) -> Result<PatternSpec, String> {
    let mut sha = None;
    for &(k, v) in pairs {
        if k != "sha256" {
            return Err(format!("image takes only `sha256`, got `{k}`"));
        }
        sha = Some(parse_hex(v).ok_or_else(|| format!("sha256 `{v}` is not 64 hex digits"))?);
    }
    let sha256 = sha.ok_or("image needs sha256=<64 hex digits>")?;
    Ok(PatternSpec::Image { sha256 })
}

/// One spec in list syntax, every parameter and the seed written out; parses back to an equal
/// spec.
pub fn format_spec(spec: &PatternSpec) -> String {
    match spec {
        PatternSpec::Procedural { kind, params, seed } => {
            let mut s = format!("{}:", kind.name());
            for (d, v) in kind.params().iter().zip(params) {
                // `{}` prints the shortest text that parses back to the same f32.
                s.push_str(&format!("{}={},", d.name, v));
            }
            s.push_str(&format!("seed={seed}"));
            s
        }
        PatternSpec::Image { sha256 } => format!("image:sha256={}", hex(sha256)),
    }
}

/// A whole list in list syntax.
pub fn format_list(specs: &[PatternSpec]) -> String {
    specs.iter().map(format_spec).collect::<Vec<_>>().join(";")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::patterns::image_input::sha256;

    fn err_reason(s: &str) -> (usize, String, String) {
        match parse_list(s) {
            Err(PatternError::Parse {
                index,
                item,
                reason,
            }) => (index, item, reason),
            other => panic!("expected a parse error for `{s}`, got {other:?}"),
        }
    }

    #[test]
    fn the_documented_example_parses() {
        let specs = parse_list("fbm:octaves=5,seed=3;bricks:rows=8,cols=4,seed=1").unwrap();
        assert_eq!(specs.len(), 2);
        let PatternSpec::Procedural { kind, params, seed } = &specs[0] else {
            panic!()
        };
        assert_eq!((*kind, *seed), (PatternKind::Fbm, 3));
        assert_eq!(params[0], 5.0);
        assert_eq!(params[1..], PatternKind::Fbm.default_params()[1..]);
        let PatternSpec::Procedural { kind, params, seed } = &specs[1] else {
            panic!()
        };
        assert_eq!(
            (*kind, *seed, params[0], params[1]),
            (PatternKind::Bricks, 1, 8.0, 4.0)
        );
    }

    #[test]
    fn whitespace_is_tolerated_and_seeds_default_to_the_position() {
        let specs = parse_list("  value ;\tworley : cells = 12 , mode=1 ;clouds").unwrap();
        let seeds: Vec<u64> = specs
            .iter()
            .map(|s| match s {
                PatternSpec::Procedural { seed, .. } => *seed,
                PatternSpec::Image { .. } => u64::MAX,
            })
            .collect();
        assert_eq!(seeds, [0, 1, 2]);
        assert_eq!(
            specs[1],
            PatternSpec::with_defaults(PatternKind::Worley, 1)
                .set("cells", 12.0)
                .and_then(|s| s.set("mode", 1.0))
                .unwrap()
        );
    }

    #[test]
    fn every_kind_round_trips_through_format_and_parse() {
        let mut specs: Vec<PatternSpec> = PatternKind::ALL
            .iter()
            .enumerate()
            .map(|(i, &k)| {
                let mut params = k.default_params();
                // Move every real parameter off its default, to a value with many digits.
                for (p, d) in params.iter_mut().zip(k.params()) {
                    if !d.integer {
                        *p = d.min + (d.max - d.min) * 0.318_309_87;
                    }
                }
                PatternSpec::Procedural {
                    kind: k,
                    params,
                    seed: u64::MAX - i as u64,
                }
            })
            .collect();
        specs.push(PatternSpec::Image {
            sha256: sha256(b"a user image"),
        });
        // A list holds at most MAX_PATTERNS items: round-trip the kinds in lists that fit.
        for chunk in specs.chunks(super::super::MAX_PATTERNS) {
            let text = format_list(chunk);
            assert_eq!(parse_list(&text).unwrap(), chunk);
        }
        for s in &specs {
            assert_eq!(parse_list(&format_spec(s)).unwrap(), vec![s.clone()]);
        }
    }

    #[test]
    fn image_items_need_exactly_a_valid_digest() {
        let d = sha256(b"x");
        let text = format!("image:sha256={}", hex(&d));
        assert_eq!(
            parse_list(&text).unwrap(),
            vec![PatternSpec::Image { sha256: d }]
        );
        assert!(err_reason("image").2.contains("sha256"));
        assert!(err_reason("image:sha256=abc").2.contains("64 hex"));
        assert!(
            err_reason(&format!("{text},seed=1"))
                .2
                .contains("only `sha256`")
        );
    }

    #[test]
    fn errors_name_the_offending_item_and_reason() {
        let (i, item, r) = err_reason("fbm;marble:scale=2");
        assert_eq!((i, item.as_str()), (2, "marble:scale=2"));
        assert!(r.contains("unknown kind `marble`"));
        assert!(
            err_reason("fbm:colour=3")
                .2
                .contains("no parameter `colour`")
        );
        assert!(err_reason("fbm:octaves=five").2.contains("not a number"));
        assert!(err_reason("fbm:octaves=11").2.contains("out of range"));
        assert!(err_reason("fbm:octaves=2.5").2.contains("whole number"));
        assert!(err_reason("fbm:persistence=NaN").2.contains("finite"));
        assert!(err_reason("fbm:persistence=inf").2.contains("finite"));
        assert!(err_reason("fbm:seed=-1").2.contains("seed"));
        assert!(err_reason("fbm:seed=1.5").2.contains("seed"));
        assert!(err_reason("fbm:octaves=3,octaves=4").2.contains("twice"));
        assert!(err_reason("fbm:octaves").2.contains("key=value"));
        assert!(err_reason("fbm:=3").2.contains("key=value"));
        assert!(err_reason("fbm:").2.contains("key=value"));
        assert_eq!(err_reason("fbm;;value").0, 2);
        assert!(err_reason("fbm;").2.contains("empty item"));
    }

    #[test]
    fn list_length_is_bounded() {
        assert!(matches!(
            parse_list(""),
            Err(PatternError::Count { count: 0, .. })
        ));
        assert!(matches!(
            parse_list("   "),
            Err(PatternError::Count { count: 0, .. })
        ));
        assert_eq!(parse_list(&vec!["fbm"; 16].join(";")).unwrap().len(), 16);
        assert!(matches!(
            parse_list(&vec!["fbm"; 17].join(";")),
            Err(PatternError::Count { count: 17, .. })
        ));
        assert!(parse_list(&"x".repeat(MAX_LIST_LEN + 1)).is_err());
    }
}
