//! Contract: `docs/tutorial.md` shows what spatula does. Its Scheme blocks run in order in
//! one session (seed 0) and every `;; =>` value is what the REPL prints; its console
//! blocks run the commands and every line shown is in the output, in order (`...` skips
//! lines). `SPATULA_BLESS=1 cargo test --test tutorial` rewrites the `;; =>` values from a
//! run (read the diff before committing it).

use std::path::PathBuf;

use spatula::examples::{run_block, scheme_blocks, Outcome, Printing};
use spatula::Session;

fn tutorial_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/tutorial.md")
}

/// Every scheme block's outcomes, in order.
fn run_all(text: &str) -> Vec<Vec<Outcome>> {
    let mut s = Session::with_seed(0).unwrap();
    scheme_blocks(text)
        .into_iter()
        .map(|b| run_block(&mut s, b, Printing::Repl))
        .collect()
}

/// `text` with each block's `;; =>` lines replaced by what the run gave.
fn blessed(text: &str, outcomes: &[Vec<Outcome>]) -> String {
    let mut out = String::new();
    let mut block = 0;
    let mut in_block = false;
    let mut stated = Vec::new().into_iter();
    for line in text.lines() {
        if line == "```scheme" {
            in_block = true;
            stated = outcomes[block]
                .iter()
                .filter(|o| o.stated.is_some())
                .cloned()
                .collect::<Vec<_>>()
                .into_iter();
            block += 1;
        } else if in_block && line == "```" {
            in_block = false;
        }
        let t = line.trim_start();
        if in_block && (t.starts_with(";; =>") || t.starts_with(";; error:")) {
            let o = stated.next().expect("one outcome per check");
            if t.starts_with(";; =>") {
                let indent = &line[..line.len() - t.len()];
                let got = o.got.unwrap_or_else(|e| format!("ERROR {e}"));
                out.push_str(&format!("{indent};; => {got}\n"));
                continue;
            }
        }
        out.push_str(line);
        out.push('\n');
    }
    out
}

#[test]
fn every_scheme_block_gives_what_the_tutorial_shows() {
    let text = std::fs::read_to_string(tutorial_path()).unwrap();
    let outcomes = run_all(&text);
    if std::env::var("SPATULA_BLESS").is_ok_and(|v| v == "1") {
        std::fs::write(tutorial_path(), blessed(&text, &outcomes)).unwrap();
        return;
    }
    let mut problems = Vec::new();
    let mut checks = 0;
    for o in outcomes.iter().flatten() {
        checks += usize::from(o.stated.is_some());
        if !o.ok {
            problems.push(format!(
                "{}\n  shown: {}\n  got:   {:?}",
                o.form,
                o.stated.as_deref().unwrap_or("(runs without error)"),
                o.got
            ));
        }
    }
    assert!(
        problems.is_empty(),
        "docs/tutorial.md is out of date:\n{}",
        problems.join("\n")
    );
    assert!(checks >= 35, "{checks} checked values");
}

/// The console blocks: (command line, expected lines).
fn console_blocks(text: &str) -> Vec<(String, Vec<String>)> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(start) = rest.find("```console\n") {
        let after = &rest[start + 11..];
        let end = after.find("```").expect("a closed console block");
        let mut current: Option<(String, Vec<String>)> = None;
        for line in after[..end].lines() {
            if let Some(cmd) = line.strip_prefix("$ ") {
                out.extend(current.take());
                current = Some((cmd.to_string(), Vec::new()));
            } else if let Some((_, lines)) = current.as_mut() {
                lines.push(line.to_string());
            }
        }
        out.extend(current);
        rest = &after[end + 3..];
    }
    out
}

#[test]
fn every_console_block_prints_what_the_tutorial_shows() {
    let text = std::fs::read_to_string(tutorial_path()).unwrap();
    let blocks = console_blocks(&text);
    assert!(!blocks.is_empty());
    for (cmd, expected) in blocks {
        let mut words = cmd.split_whitespace();
        assert_eq!(words.next(), Some("spatula"), "{cmd}");
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_spatula"))
            .args(words)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        assert!(out.status.success(), "{cmd} failed");
        let stdout = String::from_utf8_lossy(&out.stdout);
        let mut lines = stdout.lines();
        let mut skipping = false;
        for want in expected {
            if want == "..." {
                skipping = true;
                continue;
            }
            let found = if skipping {
                lines.any(|l| l == want)
            } else {
                lines.next() == Some(want.as_str())
            };
            assert!(
                found,
                "{cmd}: the line {want:?} is not where the tutorial shows it:\n{stdout}"
            );
            skipping = false;
        }
    }
}

/// The README's "Your own robot" section: its Scheme blocks run in order in one session and
/// give what they show.
#[test]
fn the_readmes_own_robot_section_gives_what_it_shows() {
    let readme =
        std::fs::read_to_string(PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("README.md"))
            .unwrap();
    let start = readme.find("## Your own robot").expect("the section");
    let end = start
        + readme[start..]
            .find("\n## Embedding")
            .expect("the next section");
    let outcomes = run_all(&readme[start..end]);
    let mut checks = 0;
    for o in outcomes.iter().flatten() {
        checks += usize::from(o.stated.is_some());
        assert!(
            o.ok,
            "README.md, Your own robot: {}\n  shown: {}\n  got:   {:?}",
            o.form,
            o.stated.as_deref().unwrap_or("(runs without error)"),
            o.got
        );
    }
    assert!(checks >= 6, "{checks} checked values");
}
