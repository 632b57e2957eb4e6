//! `openapi.yaml` and the router must describe the same API.

use std::collections::BTreeSet;

use serde_norway::Value;
use swatch_server::routes::endpoints;

const METHODS: [&str; 8] = [
    "get", "put", "post", "delete", "options", "head", "patch", "trace",
];

fn document() -> Value {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../openapi.yaml");
    let text = std::fs::read_to_string(path).expect("openapi.yaml at the workspace root");
    serde_norway::from_str(&text).expect("openapi.yaml parses")
}

fn map(v: &Value) -> &serde_norway::Mapping {
    v.as_mapping().expect("a mapping")
}

fn s(v: &Value) -> &str {
    v.as_str().expect("a string")
}

/// Follows a local `$ref` (`#/components/...`).
fn resolve<'a>(doc: &'a Value, v: &'a Value) -> &'a Value {
    match v.get("$ref").and_then(Value::as_str) {
        Some(r) => {
            let mut at = doc;
            for part in r.trim_start_matches("#/").split('/') {
                at = at.get(part).unwrap_or_else(|| panic!("dangling $ref {r}"));
            }
            resolve(doc, at)
        }
        None => v,
    }
}

/// (method, path, operation) of every operation in the document.
fn operations(doc: &Value) -> Vec<(String, String, &Value)> {
    let mut out = Vec::new();
    for (path, item) in map(&doc["paths"]) {
        for (method, op) in map(item) {
            if METHODS.contains(&s(method)) {
                out.push((s(method).to_owned(), s(path).to_owned(), op));
            }
        }
    }
    out
}

#[test]
fn the_document_is_openapi_3_1() {
    let doc = document();
    assert!(s(&doc["openapi"]).starts_with("3.1"));
    assert!(doc["components"]["schemas"]["Problem"].is_mapping());
}

#[test]
fn the_openapi_document_and_the_router_list_the_same_operations() {
    let doc = document();
    let documented: BTreeSet<(String, String)> = operations(&doc)
        .into_iter()
        .map(|(m, p, _)| (m, p))
        .collect();
    let routed: BTreeSet<(String, String)> = endpoints()
        .into_iter()
        .map(|(verb, path)| (verb.openapi_name().to_owned(), path.to_owned()))
        .collect();
    let missing: Vec<_> = routed.difference(&documented).collect();
    let extra: Vec<_> = documented.difference(&routed).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "routed but not documented: {missing:?}; documented but not routed: {extra:?}"
    );
}

#[test]
fn every_path_parameter_is_declared_and_required() {
    let doc = document();
    for (path, item) in map(&doc["paths"]) {
        let path = s(path);
        let wanted: BTreeSet<&str> = path
            .split('/')
            .filter_map(|seg| seg.strip_prefix('{').and_then(|x| x.strip_suffix('}')))
            .collect();
        for (method, op) in map(item) {
            if !METHODS.contains(&s(method)) {
                continue;
            }
            let mut declared = BTreeSet::new();
            for list in [item.get("parameters"), op.get("parameters")]
                .into_iter()
                .flatten()
            {
                for p in list.as_sequence().unwrap() {
                    let p = resolve(&doc, p);
                    if p["in"] == "path" {
                        assert_eq!(p["required"], Value::Bool(true), "{path}: {:?}", p["name"]);
                        declared.insert(s(&p["name"]));
                    }
                }
            }
            assert_eq!(declared, wanted, "{} {path}", s(method));
        }
    }
}

#[test]
fn every_operation_has_an_id_a_success_and_problem_json_errors() {
    let doc = document();
    let mut ids = BTreeSet::new();
    for (method, path, op) in operations(&doc) {
        assert!(
            ids.insert(s(&op["operationId"]).to_owned()),
            "duplicate id at {path}"
        );
        let responses = map(&op["responses"]);
        assert!(
            responses.keys().any(|k| s(k).starts_with('2')),
            "{method} {path} has no success"
        );
        for (status, response) in responses {
            let code: u16 = s(status).parse().expect("numeric statuses");
            if code < 400 {
                continue;
            }
            let response = resolve(&doc, response);
            let content = &response["content"]["application/problem+json"]["schema"];
            assert_eq!(
                content.get("$ref").and_then(Value::as_str),
                Some("#/components/schemas/Problem"),
                "{method} {path} {code}"
            );
        }
    }
}

#[test]
fn authenticated_routes_say_so_and_operations_routes_do_not() {
    let doc = document();
    assert!(doc["security"][0].get("bearer").is_some());
    for (method, path, op) in operations(&doc) {
        let open = op
            .get("security")
            .and_then(Value::as_sequence)
            .is_some_and(|s| s.is_empty());
        assert_eq!(open, !path.starts_with("/v1/"), "{method} {path}");
        if !open {
            assert!(
                op["responses"].get("401").is_some(),
                "{method} {path} documents no 401"
            );
        }
    }
}

#[test]
fn response_links_name_real_operations_and_their_path_parameters() {
    let doc = document();
    let ops = operations(&doc);
    let mut links = 0;
    for (_, _, op) in &ops {
        for (_, response) in map(&op["responses"]) {
            let Some(found) = resolve(&doc, response).get("links") else {
                continue;
            };
            for (name, link) in map(found) {
                let target = s(&link["operationId"]);
                let (_, path, _) = ops
                    .iter()
                    .find(|(_, _, o)| o["operationId"].as_str() == Some(target))
                    .unwrap_or_else(|| panic!("link {name:?}: no operation {target}"));
                for (param, expr) in map(&link["parameters"]) {
                    assert!(
                        path.contains(&format!("{{{}}}", s(param))),
                        "link {name:?}: {target} ({path}) has no path parameter {param:?}"
                    );
                    assert!(s(expr).starts_with("$response.body#/"), "link {name:?}");
                }
                links += 1;
            }
        }
    }
    // Submitting a capture and importing a material lead to the operations on their ids.
    assert!(links >= 7, "only {links} links");
}

#[test]
fn the_documented_bounds_are_the_ones_the_code_enforces() {
    use swatch_core::limits;
    let doc = document();
    let n = |v: &Value| v.as_u64().expect("a whole number");
    let options = &doc["components"]["schemas"]["CaptureOptions"]["properties"];
    let res = &options["resolution"];
    assert_eq!(n(&res["minimum"]), u64::from(limits::MIN_RESOLUTION));
    assert_eq!(n(&res["maximum"]), u64::from(limits::MAX_RESOLUTION));
    assert_eq!(n(&res["multipleOf"]), u64::from(limits::RESOLUTION_STEP));
    assert_eq!(n(&res["default"]), u64::from(limits::DEFAULT_RESOLUTION));
    let iters = &options["iterations"];
    assert_eq!(n(&iters["minimum"]), 1);
    assert_eq!(n(&iters["maximum"]), u64::from(limits::MAX_ITERATIONS));
    assert_eq!(n(&iters["default"]), u64::from(limits::DEFAULT_ITERATIONS));
    let list = options["patterns"]["oneOf"]
        .as_sequence()
        .and_then(|alts| alts.iter().find(|a| a["type"].as_str() == Some("array")))
        .expect("a list form of patterns");
    assert_eq!(n(&list["maxItems"]), limits::MAX_PATTERNS as u64);
    let edit = &doc["components"]["schemas"]["EditOptions"]["properties"];
    assert_eq!(n(&edit["iterations"]["minimum"]), 1);
    assert_eq!(
        n(&edit["iterations"]["maximum"]),
        u64::from(limits::MAX_ITERATIONS)
    );
    assert_eq!(
        n(&edit["iterations"]["default"]),
        u64::from(limits::DEFAULT_EDIT_ITERATIONS)
    );
    let edits = edit["patterns"]["oneOf"]
        .as_sequence()
        .and_then(|alts| alts.iter().find(|a| a["type"].as_str() == Some("array")))
        .expect("a list of pattern edits");
    assert_eq!(n(&edits["maxItems"]), limits::MAX_PATTERNS as u64);
    let children = &doc["paths"]["/v1/materials/{id}/children"]["get"]["parameters"][0]["schema"];
    assert_eq!(
        n(&children["maximum"]),
        u64::from(swatch_store::MAX_LIST_LIMIT)
    );
    assert_eq!(
        n(&children["default"]),
        u64::from(swatch_server::routes::materials::children::DEFAULT_CHILDREN_LIMIT)
    );
    let law = &doc["components"]["schemas"]["DetailLaw"]["properties"];
    assert_eq!(
        n(&law["levels"]["maxItems"]),
        swatch_core::maps::MAX_BANDS as u64
    );
    let size = &doc["components"]["parameters"]["Size"]["schema"];
    assert_eq!(n(&size["maximum"]), u64::from(limits::MAX_MAP_SIZE));
    assert_eq!(
        n(&size["default"]),
        u64::from(swatch_core::maps::DEFAULT_SIZE)
    );
}
