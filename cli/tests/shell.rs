//! `ridx completions <shell>` and `ridx man`: what a packager installs.

use std::process::Command;

fn ridx(args: &[&str]) -> (String, bool) {
    let out = Command::new(env!("CARGO_BIN_EXE_ridx")).args(args).output().expect("run ridx");
    (String::from_utf8(out.stdout).unwrap(), out.status.success())
}

const SUBCOMMANDS: [&str; 7] = ["decode", "encode", "sizes", "unmac", "capture", "completions", "man"];

#[test]
fn completions_for_every_shell_know_every_subcommand() {
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let (script, ok) = ridx(&["completions", shell]);
        assert!(ok, "{shell}");
        for sub in SUBCOMMANDS {
            assert!(script.contains(sub), "{shell} completion lacks {sub}");
        }
        assert!(script.contains("strict"), "{shell}: the options are there too");
    }
    let (_, ok) = ridx(&["completions", "tcsh"]);
    assert!(!ok, "an unknown shell is refused");
}

#[test]
fn the_man_page_is_roff_naming_every_subcommand() {
    let (page, ok) = ridx(&["man"]);
    assert!(ok);
    assert!(page.contains(".TH ridx 1"), "{page}");
    assert!(page.contains(".SH NAME"));
    for sub in SUBCOMMANDS {
        assert!(page.contains(sub), "the man page lacks {sub}");
    }
}
