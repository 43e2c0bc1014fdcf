//! Every `ridx …` command of the README (from the `## Command line` section
//! on) and of the guide's pages (`docs/*.md`, all of each) runs as written,
//! against the built binary:
//!
//! - in a ```` ```sh ```` block, each command line (with its `\` continuations)
//!   must exit with status 0 and print something;
//! - in a ```` ```text ```` block, each `$ ridx …` line is run and what it
//!   prints must be the lines shown under it, exactly.
//!
//! Commands are run by `sh -c` with the binary's folder first on `PATH`, in an
//! empty temporary folder that is also `HOME`. A command that names the
//! shared sample capture (`odid_wifi_sample.pcap`, not part of a clone) runs
//! in the ignored test below, from `$RIDX_SHARED/captures`.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A command of the README and what it must print (`None`: anything, but
/// status 0).
#[derive(Debug)]
struct Example {
    file: String,
    line: usize,
    command: String,
    output: Option<String>,
}

const SHARED_CAPTURE: &str = "odid_wifi_sample.pcap";

fn examples() -> Vec<Example> {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../README.md")).unwrap();
    let start = readme.lines().position(|l| l == "## Command line").expect("a `## Command line` section");
    examples_in("README.md", &readme, start)
}

/// The commands of every page of the guide, from its first line.
fn guide_examples() -> Vec<Example> {
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs");
    let mut pages: Vec<PathBuf> = std::fs::read_dir(&docs)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    pages.sort();
    assert!(pages.len() >= 8, "the guide's pages: {pages:?}");
    let mut examples = Vec::new();
    for page in pages {
        let name = format!("docs/{}", page.file_name().unwrap().to_string_lossy());
        examples.extend(examples_in(&name, &std::fs::read_to_string(&page).unwrap(), 0));
    }
    examples
}

/// The commands of `text` from its line `start` (0-based) on.
fn examples_in(file: &str, text: &str, start: usize) -> Vec<Example> {
    let lines: Vec<&str> = text.lines().collect();
    let mut examples = Vec::new();
    let mut i = start;
    while i < lines.len() {
        let fence = lines[i];
        i += 1;
        let kind = match fence {
            "```sh" => "sh",
            "```text" => "text",
            _ => continue,
        };
        let mut block = Vec::new();
        while i < lines.len() && lines[i] != "```" {
            block.push((i + 1, lines[i]));
            i += 1;
        }
        i += 1;
        let mut b = 0;
        while b < block.len() {
            let (number, text) = block[b];
            b += 1;
            let command = match kind {
                "sh" => text.trim_start(),
                _ => match text.strip_prefix("$ ") {
                    Some(command) => command,
                    None => continue,
                },
            };
            if !command.starts_with("ridx ") && command != "ridx" {
                continue;
            }
            let mut command = command.to_string();
            while command.ends_with('\\') && b < block.len() {
                command.pop();
                command.push_str(block[b].1.trim_start());
                b += 1;
            }
            let output = (kind == "text").then(|| {
                let mut out = String::new();
                while b < block.len() && !block[b].1.starts_with("$ ") {
                    out.push_str(block[b].1);
                    out.push('\n');
                    b += 1;
                }
                out
            });
            examples.push(Example { file: file.to_string(), line: number, command, output });
        }
    }
    examples
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ridx-readme-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The README's commands are written from the repository root: its test
    // data is reachable at the same relative path from the scratch folder.
    let link = dir.join("tests");
    if !link.exists() {
        std::os::unix::fs::symlink(concat!(env!("CARGO_MANIFEST_DIR"), "/../tests"), &link).unwrap();
    }
    dir
}

/// Trailing spaces of each line do not count (an editor may strip them).
fn normalised(text: &str) -> String {
    text.lines().map(str::trim_end).collect::<Vec<_>>().join("\n").trim_end().to_string()
}

fn run(example: &Example, dir: &Path) {
    let bin_dir = Path::new(env!("CARGO_BIN_EXE_ridx")).parent().unwrap();
    let path = std::env::join_paths(
        std::iter::once(bin_dir.to_path_buf()).chain(std::env::split_paths(&std::env::var_os("PATH").unwrap())),
    )
    .unwrap();
    let out = Command::new("sh")
        .args(["-c", &example.command])
        .current_dir(dir)
        .env("PATH", path)
        .env("HOME", dir)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let context = format!(
        "{}:{}: `{}`\nstatus {}, stderr: {}",
        example.file,
        example.line,
        example.command,
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    match &example.output {
        None => {
            assert!(out.status.success(), "{context}");
            assert!(!stdout.trim().is_empty(), "{context}: prints nothing");
        }
        Some(expected) => assert_eq!(normalised(&stdout), normalised(expected), "{context}"),
    }
}

#[test]
fn every_readme_command_runs_as_written() {
    let examples = examples();
    let (shared, own): (Vec<&Example>, Vec<&Example>) =
        examples.iter().partition(|e| e.command.contains(SHARED_CAPTURE));
    assert!(own.len() >= 8, "the README's commands were found: {examples:#?}");
    assert!(own.iter().filter(|e| e.output.is_some()).count() >= 3, "with their output: {examples:#?}");
    // Only the shared-capture example is left to the ignored test.
    assert_eq!(shared.len(), 1, "{shared:#?}");
    let dir = temp_dir("own");
    for example in own {
        assert!(!example.command.contains('…'), "README.md:{}: `…` is not a command", example.line);
        run(example, &dir);
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn every_guide_command_runs_as_written() {
    let examples = guide_examples();
    let own: Vec<&Example> = examples.iter().filter(|e| !e.command.contains(SHARED_CAPTURE)).collect();
    assert!(own.len() >= 15, "the guide's commands were found: {examples:#?}");
    assert!(own.iter().filter(|e| e.output.is_some()).count() >= 6, "with their output: {examples:#?}");
    let dir = temp_dir("guide");
    for example in own {
        assert!(!example.command.contains('…'), "{}:{}: `…` is not a command", example.file, example.line);
        run(example, &dir);
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
#[ignore = "needs ../shared/captures beside the repository (or RIDX_SHARED); run with --ignored"]
fn readme_commands_on_the_shared_capture() {
    let shared = match std::env::var_os("RIDX_SHARED") {
        Some(dir) => PathBuf::from(dir),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared"),
    };
    let captures = shared.join("captures");
    assert!(captures.join(SHARED_CAPTURE).exists(), "{} is absent (set RIDX_SHARED)", captures.display());
    let examples: Vec<Example> = examples().into_iter().chain(guide_examples()).collect();
    let shared: Vec<&Example> = examples.iter().filter(|e| e.command.contains(SHARED_CAPTURE)).collect();
    // The README's one and the receiving page's.
    assert!(shared.iter().any(|e| e.file == "README.md") && shared.iter().any(|e| e.file == "docs/receiving.md"));
    for example in shared {
        run(example, &captures);
    }
}
