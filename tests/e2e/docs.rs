//! The documents that cite tests name tests that exist, so they cannot go stale.

use std::collections::BTreeSet;
use std::path::Path;

/// Every `fn NAME(` under `dir`'s `*.rs` files, recursively.
fn test_functions(dir: &Path, found: &mut BTreeSet<String>) {
    for entry in std::fs::read_dir(dir).unwrap().flatten() {
        let path = entry.path();
        if path.is_dir() {
            test_functions(&path, found);
        } else if path.extension().is_some_and(|ext| ext == "rs") {
            let source = std::fs::read_to_string(&path).unwrap();
            for rest in source.split("fn ").skip(1) {
                let name: String = rest
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if rest[name.len()..].starts_with('(') {
                    found.insert(name);
                }
            }
        }
    }
}

/// The backticked snake_case names of the tests column of the API page's tables.
fn cited_tests(page: &str) -> Vec<String> {
    let mut cited = Vec::new();
    for row in page.lines().filter(|line| line.starts_with('|')) {
        let Some(tests) = row.trim_end_matches('|').rsplit('|').next() else {
            continue;
        };
        for quoted in tests.split('`').skip(1).step_by(2) {
            if quoted.contains('_')
                && quoted
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
            {
                cited.push(quoted.to_string());
            }
        }
    }
    cited
}

#[test]
fn every_test_the_api_page_cites_exists() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut functions = BTreeSet::new();
    for dir in ["engine", "tests/e2e", "graph", "agent/src", "protocol"] {
        test_functions(&root.join(dir), &mut functions);
    }
    let page = std::fs::read_to_string(root.join("docs/mineflayer-api.md")).unwrap();
    let cited = cited_tests(&page);
    assert!(cited.len() > 50, "the page cites tests: {cited:?}");
    let missing: Vec<&String> = cited
        .iter()
        .filter(|name| !functions.contains(*name))
        .collect();
    assert!(
        missing.is_empty(),
        "docs/mineflayer-api.md cites tests that do not exist: {missing:?}"
    );
}
