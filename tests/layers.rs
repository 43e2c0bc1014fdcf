//! The library's layers use each other only as `docs/architecture.md` draws
//! them: every `crate::…` path and every `super::…` path that climbs out of
//! its layer, in every file of `src/<layer>/`, names a layer this table
//! allows. Paths through the crate root's re-exports (`crate::Location`,
//! `crate::tracker`, `crate::unmac`) count for the layer they come from, read
//! from `src/lib.rs` itself.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Which layer may use which (the library's folders under `src/`). The same
/// table is drawn in `docs/architecture.md`; change both together.
const ALLOWED: &[(&str, &[&str])] = &[
    ("codec", &[]),
    ("transport", &[]),
    ("receiving", &["codec", "transport"]),
    ("evaluation", &["codec"]),
    ("trust", &["codec", "transport", "receiving", "evaluation"]),
    ("study", &["codec", "evaluation"]),
    ("json_lines", &["codec", "transport", "receiving", "evaluation", "trust"]),
];

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn layers() -> Vec<&'static str> {
    ALLOWED.iter().map(|(layer, _)| *layer).collect()
}

/// The crate root's names and the layer each comes from: the layers
/// themselves, and every `pub use` of `src/lib.rs` (`pub use codec::json`,
/// `pub use evaluation as unmac`, `pub use auth::{AuthPage, …}`); a glob
/// (`pub use units::*`) makes its layer the answer for any other name.
struct Root {
    names: BTreeMap<String, &'static str>,
    glob_layers: BTreeSet<&'static str>,
}

impl Root {
    fn read() -> Root {
        let lib = std::fs::read_to_string(src().join("lib.rs")).unwrap();
        let mut names: BTreeMap<String, &'static str> = layers().into_iter().map(|l| (l.to_string(), l)).collect();
        let mut glob_layers = BTreeSet::new();
        let code = strip_comments(&lib);
        // Statements in order: a later `pub use auth::{…}` finds `auth` already
        // mapped by an earlier `pub use codec::{auth, …}`.
        for statement in code.split(';') {
            let statement = statement.split_whitespace().collect::<Vec<_>>().join(" ");
            let Some(path) = statement.rsplit_once("pub use ").map(|(_, p)| p.trim().to_string()) else { continue };
            let (head, rest) = path.split_once("::").unwrap_or((path.as_str(), ""));
            let head = head.split_whitespace().next().unwrap();
            let layer = *names.get(head).unwrap_or_else(|| panic!("src/lib.rs: `pub use {path}`: {head} is no layer"));
            if let Some((_, alias)) = path.split_once(" as ") {
                names.insert(alias.trim().to_string(), layer);
                continue;
            }
            let rest = rest.trim().trim_start_matches('{').trim_end_matches('}');
            for item in rest.split(',').map(str::trim).filter(|i| !i.is_empty()) {
                if item == "*" || item.ends_with("::*") {
                    glob_layers.insert(layer);
                } else {
                    let name = item.rsplit("::").next().unwrap();
                    let name = name.rsplit(" as ").next().unwrap().trim();
                    names.insert(name.to_string(), layer);
                }
            }
        }
        Root { names, glob_layers }
    }

    fn layer_of(&self, name: &str) -> &'static str {
        if let Some(layer) = self.names.get(name) {
            return layer;
        }
        assert_eq!(self.glob_layers.len(), 1, "crate::{name}: not a root name, and the globs of lib.rs are ambiguous");
        self.glob_layers.iter().next().unwrap()
    }
}

/// The text with `//` comments (doc comments too) and `/* */` comments
/// removed; string contents are kept (a path in a string is not a use).
fn strip_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    let mut in_string = false;
    while let Some(c) = chars.next() {
        if in_string {
            out.push(c);
            if c == '\\' {
                out.extend(chars.next());
            } else if c == '"' {
                in_string = false;
            }
            continue;
        }
        match (c, chars.peek()) {
            ('/', Some('/')) => {
                while chars.peek().is_some_and(|&c| c != '\n') {
                    chars.next();
                }
            }
            ('/', Some('*')) => {
                chars.next();
                let mut last = ' ';
                for c in chars.by_ref() {
                    if last == '*' && c == '/' {
                        break;
                    }
                    last = c;
                }
            }
            // A char literal holding a quote is not a string.
            ('\'', Some('"')) => {
                out.push(c);
                out.extend(chars.next());
            }
            ('"', _) => {
                in_string = true;
                out.push(c);
            }
            _ => out.push(c),
        }
    }
    out
}

fn identifier(text: &str) -> &str {
    let end = text.find(|c: char| !(c.is_alphanumeric() || c == '_')).unwrap_or(text.len());
    &text[..end]
}

/// The first segment of each path a `crate::` reference names:
/// `crate::tracker::Aircraft` → `tracker`, `crate::{Location, evaluation::Profile}`
/// → `Location`, `evaluation`.
fn crate_heads(after: &str) -> Vec<String> {
    let after = after.trim_start();
    if !after.starts_with('{') {
        return vec![identifier(after).to_string()];
    }
    let mut heads = Vec::new();
    let mut depth = 0;
    let mut item_start = true;
    for (i, c) in after.char_indices() {
        match c {
            '{' => {
                depth += 1;
                item_start = depth == 1;
                continue;
            }
            '}' => {
                depth -= 1;
                if depth == 0 {
                    break;
                }
            }
            ',' if depth == 1 => {
                item_start = true;
                continue;
            }
            c if c.is_whitespace() => continue,
            _ => {}
        }
        if item_start && depth == 1 {
            heads.push(identifier(&after[i..]).to_string());
            item_start = false;
        }
    }
    heads
}

/// A reference from one file to another layer.
#[derive(Debug)]
struct Edge {
    file: String,
    line: usize,
    to: &'static str,
    text: String,
}

/// Every layer each file of `src/<layer>/` refers to.
fn edges(root: &Root) -> BTreeMap<&'static str, Vec<Edge>> {
    let mut all = BTreeMap::new();
    for layer in layers() {
        let mut files = Vec::new();
        collect_rs(&src().join(layer), &mut files);
        assert!(!files.is_empty(), "src/{layer}/ has no Rust files");
        let mut edges = Vec::new();
        for file in files {
            let relative = file.strip_prefix(src()).unwrap();
            // The file's module path: src/evaluation/radius.rs → [evaluation, radius].
            let mut module: Vec<String> =
                relative.with_extension("").iter().map(|s| s.to_string_lossy().into_owned()).collect();
            if module.last().is_some_and(|m| m == "mod") {
                module.pop();
            }
            let code = strip_comments(&std::fs::read_to_string(&file).unwrap());
            // Inline modules (`mod tests {`, closed by a `}` at the same indentation) deepen `super::`;
            // a `#[cfg(test)]` one is test code, whose imports are not the architecture's.
            let mut inline: Vec<(usize, bool)> = Vec::new();
            let mut after_cfg_test = false;
            for (index, line) in code.lines().enumerate() {
                let indent = line.len() - line.trim_start().len();
                if inline.last().map(|(i, _)| *i) == Some(indent) && line.trim() == "}" {
                    inline.pop();
                }
                let in_test = inline.iter().any(|(_, test)| *test);
                let here = |to: &'static str| Edge {
                    file: format!("src/{}", relative.display()),
                    line: index + 1,
                    to,
                    text: line.trim().to_string(),
                };
                for (at, _) in line.match_indices("crate::").filter(|_| !in_test) {
                    // `$crate::` in a macro is the crate too; `ridx_crate::` would not be.
                    let before = line[..at].chars().next_back();
                    if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
                        continue;
                    }
                    for head in crate_heads(&line[at + "crate::".len()..]) {
                        edges.push(here(root.layer_of(&head)));
                    }
                }
                for (at, _) in line.match_indices("super::").filter(|_| !in_test) {
                    let before = line[..at].chars().next_back();
                    if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
                        continue; // the second `super::` of a chain
                    }
                    let mut rest = &line[at..];
                    let mut climbs = 0;
                    while let Some(r) = rest.strip_prefix("super::") {
                        climbs += 1;
                        rest = r;
                    }
                    let depth = module.len() + inline.len();
                    assert!(climbs <= depth, "src/{}:{}: super:: above the crate root", relative.display(), index + 1);
                    if climbs == depth {
                        // At the crate root: the next segment names the layer.
                        for head in crate_heads(rest) {
                            edges.push(here(root.layer_of(&head)));
                        }
                    }
                }
                let mut item = line.trim();
                if let Some(rest) = item.strip_prefix("pub") {
                    // `pub mod`, `pub(crate) mod`, `pub(super) mod`
                    item = rest.split_once(')').filter(|_| rest.starts_with('(')).map_or(rest, |(_, r)| r).trim_start();
                }
                let is_inline_mod = item.starts_with("mod ") && item.ends_with('{');
                if is_inline_mod {
                    inline.push((indent, after_cfg_test));
                }
                if !line.trim().is_empty() {
                    after_cfg_test = line.trim() == "#[cfg(test)]";
                }
            }
        }
        all.insert(layer, edges);
    }
    all
}

fn collect_rs(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            collect_rs(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
    out.sort();
}

#[test]
fn every_layer_uses_only_the_layers_beneath_it() {
    let root = Root::read();
    let edges = edges(&root);
    let mut forbidden = Vec::new();
    for (layer, allowed) in ALLOWED {
        for edge in &edges[layer] {
            if edge.to != *layer && !allowed.contains(&edge.to) {
                forbidden.push(format!("{}:{}: {layer} uses {}: `{}`", edge.file, edge.line, edge.to, edge.text));
            }
        }
    }
    assert!(forbidden.is_empty(), "edges the architecture does not allow:\n{}", forbidden.join("\n"));
}

/// The table is the code's, not a wish: every allowed edge is used today
/// (an unused one would let a layer start depending on another unnoticed).
#[test]
fn every_allowed_edge_is_used() {
    let root = Root::read();
    let edges = edges(&root);
    for (layer, allowed) in ALLOWED {
        for to in *allowed {
            assert!(
                edges[layer].iter().any(|e| e.to == *to),
                "{layer} may use {to} but does not: take the edge out of ALLOWED and docs/architecture.md"
            );
        }
    }
}

/// The scanner itself finds what it must: the root's re-exports, braces, `$crate`, and a `super::` chain out
/// of an inline module.
#[test]
fn the_scanner_reads_paths_as_rust_does() {
    let root = Root::read();
    assert_eq!(root.layer_of("tracker"), "receiving");
    assert_eq!(root.layer_of("unmac"), "evaluation");
    assert_eq!(root.layer_of("Location"), "codec");
    assert_eq!(root.layer_of("sizes"), "transport");
    assert_eq!(
        crate_heads("{Location, evaluation::{Profile, Parameters}, tracker::Aircraft};"),
        ["Location", "evaluation", "tracker"]
    );
    assert_eq!(crate_heads("tracker::Aircraft;"), ["tracker"]);
    assert_eq!(strip_comments("a // crate::trust\nb /* crate::study */ \"// kept\""), "a \nb  \"// kept\"");
    // src/evaluation/radius.rs's `pub(crate) mod tests` reaches `state` through super::super: evaluation
    // itself, so no edge (read as the crate root, `state` would be taken for a codec name).
    let edges = edges(&root);
    assert!(edges["evaluation"].iter().all(|e| !e.text.contains("super::super")));
    assert!(edges["trust"].iter().any(|e| e.to == "receiving"), "trust uses the tracker");
}
