//! The physics core knows nothing of the layers above it (docs/architecture.md).
//! The workspace makes the compiler enforce the direction of the crates (the core
//! crate cannot name the application's); this test checks what the compiler does
//! not: the core crate's manifest depends on no text format, chart or web crate,
//! and its sources name no application, chart or web module, read no JSON or CSV text, and
//! its names carry SI units, not the ones people type (km/h, mm, km). This test
//! reads the core's source files and fails on any of that, but for the
//! exceptions listed below with their reasons; an exception that no longer
//! matches anything fails too, so the list stays honest.
//!
//! What is read: each file up to its `#[cfg(test)]` module (tests may use
//! anything). Module paths are looked for everywhere, doc comments included
//! (an intra-doc link is a dependency too); text formats and unit names in the
//! code only (comments stripped, string literals kept: messages and field
//! names count). Unit names are matched in lower case, as fields and variables
//! are spelled; SCREAMING constants such as `limits::SPEED_KMH` are not
//! matched (limits.rs is shared by all layers by design).
#![cfg(not(target_arch = "wasm32"))]

use std::path::{Path, PathBuf};

/// The physics core and what it shares with every layer.
const CORE: &[&str] = &["crates/core/src"];

/// Crates the core must not depend on, tests included: text formats (the model and
/// track files are read by `app::files`), charts, the web, the command line.
const FORBIDDEN_DEPENDENCIES: &[&str] = &["serde_json", "csv", "csv-core", "plotters", "wasm-bindgen", "js-sys", "web-sys", "serde-wasm-bindgen", "clap", "wheel-polygon-app", "wheel-polygon"];

/// Paths of the layers above the core.
const MODULES: &[&str] = &["crate::app", "crate::plot", "crate::web", "wheel_polygon::", "wheel_polygon_app"];

/// Text formats the core must not read or write (matched case-insensitively).
const FORMATS: &[&str] = &["serde_json", "csv"];

/// Names in the units people type: `km/h`, and `_kmh`, `_mm`, `_km` at the end
/// of a name (`speed_kmh`, `diameter_mm`, `distance_km`).
const UNITS: &[&str] = &["km/h", "_kmh", "_mm", "_km"];

/// (file, what it may mention, why).
const EXCEPTIONS: &[(&str, &str, &str)] = &[
    ("crates/core/src/units.rs", "_kmh", "the conversions between the units people type and SI name their arguments in those units"),
    ("crates/core/src/units.rs", "_mm", "as above"),
    ("crates/core/src/units.rs", "_km", "as above"),
    ("crates/core/src/limits.rs", "_mm", "DIAMETER_FIELD names the wheel diameter as every form and error does (diameter_mm), so the core's own check names it the same"),
    ("crates/core/src/limits.rs", "km/h", "the allowed ranges in the units people type, shared by the application and the core's own checks (by design)"),
    (
        "crates/core/src/measured.rs",
        "_mm",
        "OrderLevel::wavelength_mm and BandLevel::{centre,low,high}_mm are fields of the measured-profile spectrum report \
         (JSON of the page and the CLI), and orders()/bands() take the diameter in mm; moving them into app::measured is open work",
    ),
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn rust_files(path: &Path, out: &mut Vec<PathBuf>) {
    if path.is_dir() {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(path).unwrap().map(|e| e.unwrap().path()).collect();
        entries.sort();
        for p in entries {
            rust_files(&p, out);
        }
    } else if path.extension().is_some_and(|e| e == "rs") {
        out.push(path.to_path_buf());
    }
}

/// The file above its test module.
fn without_tests(text: &str) -> String {
    let mut out = String::new();
    for line in text.lines() {
        if line.trim() == "#[cfg(test)]" {
            break;
        }
        out.push_str(line);
        out.push('\n');
    }
    out
}

/// The code without its comments (line, doc and block comments); string and
/// character literals are kept, so `"//"` inside a string is not a comment.
fn code_only(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < c.len() {
        let next = c.get(i + 1).copied();
        if c[i] == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if c[i] == '/' && next == Some('*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if c[i] == 'r' && (next == Some('"') || next == Some('#')) && (i == 0 || !(c[i - 1].is_alphanumeric() || c[i - 1] == '_')) {
            // A raw string r"…", r#"…"#.
            let mut j = i + 1;
            let mut hashes = 0;
            while c.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if c.get(j) != Some(&'"') {
                out.push(c[i]);
                i += 1;
                continue;
            }
            let start = i;
            j += 1;
            while j < c.len() && !(c[j] == '"' && (0..hashes).all(|h| c.get(j + 1 + h) == Some(&'#'))) {
                j += 1;
            }
            let end = (j + 1 + hashes).min(c.len());
            out.extend(&c[start..end]);
            i = end;
        } else if c[i] == '"' {
            let start = i;
            i += 1;
            while i < c.len() && c[i] != '"' {
                i += if c[i] == '\\' { 2 } else { 1 };
            }
            i = (i + 1).min(c.len());
            out.extend(&c[start..i]);
        } else if c[i] == '\'' {
            // A character literal ('x', '\n', '"'), or a lifetime ('a), which is code.
            let len = if next == Some('\\') {
                c[i + 2..].iter().position(|&x| x == '\'').map(|p| p + 3)
            } else if c.get(i + 2) == Some(&'\'') {
                Some(3)
            } else {
                None
            };
            match len {
                Some(n) => {
                    let end = (i + n).min(c.len());
                    out.extend(&c[i..end]);
                    i = end;
                }
                None => {
                    out.push(c[i]);
                    i += 1;
                }
            }
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

/// Lines of `text` containing `needle`; a unit suffix counts only at the end of
/// a name (`_km` in `distance_km`, not in `_kmh`).
fn hits(text: &str, needle: &str, ignore_case: bool) -> Vec<(usize, String)> {
    let suffix = needle.starts_with('_');
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let hay = if ignore_case { line.to_lowercase() } else { line.to_string() };
        let found = hay.match_indices(needle).any(|(at, _)| {
            !suffix || !hay[at + needle.len()..].chars().next().is_some_and(|ch| ch.is_alphanumeric() || ch == '_')
        });
        if found {
            out.push((n + 1, line.trim().to_string()));
        }
    }
    out
}

#[test]
fn the_core_knows_nothing_above_it() {
    let mut files = Vec::new();
    for p in CORE {
        let path = root().join(p);
        assert!(path.exists(), "{p} is listed as core but does not exist");
        rust_files(&path, &mut files);
    }
    assert!(files.len() > 20, "only {} core files found", files.len());
    let mut used = vec![false; EXCEPTIONS.len()];
    let mut problems = Vec::new();
    for file in &files {
        let rel = file.strip_prefix(root()).unwrap().to_string_lossy().replace('\\', "/");
        let text = without_tests(&std::fs::read_to_string(file).unwrap());
        let code = code_only(&text);
        let checks = MODULES
            .iter()
            .map(|m| (m, &text, false))
            .chain(FORMATS.iter().map(|f| (f, &code, true)))
            .chain(UNITS.iter().map(|u| (u, &code, false)));
        for (needle, hay, ignore_case) in checks {
            let found = hits(hay, needle, ignore_case);
            if found.is_empty() {
                continue;
            }
            if let Some(k) = EXCEPTIONS.iter().position(|(f, n, _)| *f == rel && n == needle) {
                used[k] = true;
                continue;
            }
            for (line, src) in found {
                problems.push(format!("{rel}:{line}: `{needle}` in the physics core: {src}"));
            }
        }
    }
    for (k, (f, n, why)) in EXCEPTIONS.iter().enumerate() {
        if !used[k] {
            problems.push(format!("exception ({f}, `{n}`: {why}) no longer matches anything: remove it"));
        }
    }
    assert!(problems.is_empty(), "the physics core reaches above itself:\n{}", problems.join("\n"));
}

#[test]
fn the_core_crate_depends_on_no_format_chart_or_web_crate() {
    let manifest: toml::Table = std::fs::read_to_string(root().join("crates/core/Cargo.toml")).unwrap().parse().unwrap();
    let mut names: Vec<String> = Vec::new();
    let mut collect = |t: &toml::Table| {
        for kind in ["dependencies", "dev-dependencies", "build-dependencies"] {
            if let Some(d) = t.get(kind).and_then(|d| d.as_table()) {
                names.extend(d.keys().cloned());
            }
        }
    };
    collect(&manifest);
    if let Some(targets) = manifest.get("target").and_then(|t| t.as_table()) {
        for t in targets.values().filter_map(|t| t.as_table()) {
            collect(t);
        }
    }
    assert!(names.iter().any(|n| n == "nalgebra"), "the manifest was not read: {names:?}");
    let bad: Vec<&String> = names.iter().filter(|n| FORBIDDEN_DEPENDENCIES.contains(&n.as_str())).collect();
    assert!(bad.is_empty(), "the physics core depends on {bad:?}");
}

#[test]
fn comments_are_stripped_and_strings_kept() {
    let code = code_only("let a = \"x // y_mm\"; // diameter_mm\n/* speed_kmh */ let c = '\"'; let l: &'a str = r#\"csv\"#;\n");
    assert!(code.contains("x // y_mm"), "{code}");
    assert!(!code.contains("diameter_mm") && !code.contains("speed_kmh"), "{code}");
    assert!(code.contains("r#\"csv\"#") && code.contains("&'a str"), "{code}");
    assert_eq!(hits("distance_km, speed_kmh", "_km", false).len(), 1);
    assert!(hits("speed_kmh_x", "_kmh", false).is_empty());
    assert_eq!(hits("Read CSV", "csv", true).len(), 1);
    assert_eq!(without_tests("a\n#[cfg(test)]\nmod tests { crate::app }\n"), "a\n");
}

/// The file above its test module (`#[cfg(test)]` followed by `mod`; a lone
/// `#[cfg(test)]` item keeps the code after it).
fn above_test_module(text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let end = (0..lines.len())
        .find(|&i| lines[i].trim() == "#[cfg(test)]" && lines.get(i + 1).is_some_and(|l| l.trim_start().starts_with("mod ")))
        .unwrap_or(lines.len());
    lines[..end].join("\n")
}

/// The identifiers that follow `prefix` in `code` (`crate::wheelset::X` gives `wheelset`).
fn names_after(code: &str, prefix: &str) -> Vec<String> {
    code.match_indices(prefix)
        .filter(|(i, _)| *i == 0 || !code[..*i].ends_with(|c: char| c.is_alphanumeric() || c == '_'))
        .map(|(i, _)| code[i + prefix.len()..].chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect())
        .collect()
}

/// One crate's modules (the top-level ones of `src`) and the top-level modules each
/// names: `crate::m`, and `super::m` in a top-level file. Comments and test modules
/// aside.
fn module_graph(src: &Path) -> std::collections::BTreeMap<String, std::collections::BTreeSet<String>> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut graph: std::collections::BTreeMap<String, std::collections::BTreeSet<String>> = Default::default();
    for f in &files {
        let rel = f.strip_prefix(src).unwrap();
        let parts: Vec<String> = rel.with_extension("").iter().map(|p| p.to_string_lossy().into_owned()).filter(|p| p != "mod").collect();
        if parts.is_empty() || parts == ["lib"] || parts == ["main"] {
            continue;
        }
        let code = code_only(&above_test_module(&std::fs::read_to_string(f).unwrap()));
        let mut deps: Vec<String> = names_after(&code, "crate::");
        if parts.len() == 1 {
            deps.extend(names_after(&code, "super::"));
        }
        let me = parts[0].clone();
        graph.entry(me.clone()).or_default().extend(deps.into_iter().filter(|d| *d != me));
    }
    let known: std::collections::BTreeSet<String> = graph.keys().cloned().collect();
    for deps in graph.values_mut() {
        deps.retain(|d| known.contains(d));
    }
    graph
}

/// A cycle of `graph`, as the path that closes it, if there is one.
fn a_cycle(graph: &std::collections::BTreeMap<String, std::collections::BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        u: &str,
        g: &std::collections::BTreeMap<String, std::collections::BTreeSet<String>>,
        state: &mut std::collections::BTreeMap<String, u8>,
        path: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        state.insert(u.to_string(), 1);
        path.push(u.to_string());
        for v in g.get(u).into_iter().flatten() {
            match state.get(v.as_str()).copied().unwrap_or(0) {
                1 => {
                    let from = path.iter().position(|p| p == v).unwrap();
                    let mut c = path[from..].to_vec();
                    c.push(v.clone());
                    return Some(c);
                }
                0 => {
                    if let Some(c) = visit(v, g, state, path) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        path.pop();
        state.insert(u.to_string(), 2);
        None
    }
    let mut state = Default::default();
    graph.keys().find_map(|k| visit(k, graph, &mut state, &mut Vec::new()))
}

#[test]
fn no_module_imports_one_that_imports_it_back() {
    // Issue 24: no import cycles in any crate or in www/. The crates' own direction is
    // the compiler's; inside each crate, the top-level modules form no cycle.
    for src in ["crates/core/src", "crates/app/src", "crates/cli/src", "src/web"] {
        let g = module_graph(&root().join(src));
        assert!(g.len() > 3 || src == "src/web", "{src}: {g:?}");
        assert_eq!(a_cycle(&g), None, "{src}: modules import each other");
    }
    // The page's modules (ES imports between www/*.js and www/lib/*.js).
    let mut g: std::collections::BTreeMap<String, std::collections::BTreeSet<String>> = Default::default();
    for dir in ["www", "www/lib"] {
        for e in std::fs::read_dir(root().join(dir)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_none_or(|x| x != "js") {
                continue;
            }
            let name = p.strip_prefix(root().join("www")).unwrap().to_string_lossy().into_owned();
            let text = std::fs::read_to_string(&p).unwrap();
            let base = Path::new(&name).parent().unwrap().to_path_buf();
            let deps = text.split("from '").skip(1).chain(text.split("import('").skip(1)).filter_map(|t| t.split('\'').next()).filter(|t| t.starts_with('.')).map(|t| {
                let mut path = base.clone();
                for part in t.split('/') {
                    match part {
                        "." => {}
                        ".." => {
                            path.pop();
                        }
                        p => path.push(p),
                    }
                }
                path.to_string_lossy().into_owned()
            });
            g.entry(name).or_default().extend(deps);
        }
    }
    assert!(g.contains_key("main.js") && g["main.js"].contains("fields.js"), "{g:?}");
    assert_eq!(a_cycle(&g), None, "www: modules import each other");
    // The test sees a cycle when there is one.
    let mut c: std::collections::BTreeMap<String, std::collections::BTreeSet<String>> = Default::default();
    c.entry("a".into()).or_default().insert("b".into());
    c.entry("b".into()).or_default().insert("a".into());
    assert_eq!(a_cycle(&c), Some(vec!["a".to_string(), "b".into(), "a".into()]));
}
