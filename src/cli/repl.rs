//! `spatula repl`: an interactive session.
//!
//! Input continues over several lines while parentheses are open. Ctrl-C at the prompt
//! clears the input; Ctrl-C during an evaluation interrupts it and keeps the session;
//! Ctrl-D exits. History is kept in `~/.spatula_history`. Tab completes the vocabulary
//! and the current world's names; a line starting with `,` is a short command (`,help`).
//! Results print with floats rounded to four decimals.

use std::cell::RefCell;
use std::path::PathBuf;
use std::process::ExitCode;
use std::rc::Rc;

use anyhow::Result;
use rustyline::error::ReadlineError;
use rustyline::history::DefaultHistory;
use rustyline::Editor;
use spatula::{EvalErrorKind, Session};

use super::commands;
use super::complete::{Names, ReplHelper};

const PROMPT: &str = "spatula> ";
const CONTINUE: &str = "     ... ";

fn history_file() -> Option<PathBuf> {
    std::env::var_os("SPATULA_HISTORY")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".spatula_history")))
}

/// True when `text` holds only complete expressions: every `(` or `[` closed, no open
/// string. Comments (`;` to the end of the line) and character literals are skipped.
pub fn input_complete(text: &str) -> bool {
    let mut depth: i64 = 0;
    let mut chars = text.chars().peekable();
    let mut in_string = false;
    while let Some(c) = chars.next() {
        if in_string {
            match c {
                '\\' => {
                    chars.next();
                }
                '"' => in_string = false,
                _ => {}
            }
            continue;
        }
        match c {
            '"' => in_string = true,
            ';' => {
                for d in chars.by_ref() {
                    if d == '\n' {
                        break;
                    }
                }
            }
            '#' if chars.peek() == Some(&'\\') => {
                chars.next();
                chars.next();
            }
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            _ => {}
        }
    }
    // Too many closing parentheses is complete too: the reader reports the error.
    !in_string && depth <= 0
}

/// Runs the REPL until Ctrl-D.
pub fn main(seed: u64, sandbox: &super::SandboxArgs) -> Result<ExitCode> {
    let mut session = sandbox.session(seed)?;
    session.print_notices(true);
    let names = Rc::new(RefCell::new(Names::new()));
    names.borrow_mut().refresh_world(&mut session);
    let mut editor: Editor<ReplHelper, DefaultHistory> = Editor::new()?;
    editor.set_helper(Some(ReplHelper(names.clone())));
    // After the editor: rustyline installs a SIGINT handler of its own when it is made.
    // While it reads a line the terminal is raw and Ctrl-C arrives as a key; while an
    // evaluation runs, SIGINT reaches this handler and interrupts it.
    let interrupter = session.interrupter();
    let _ = ctrlc::set_handler(move || interrupter.interrupt());
    // A bar while a designator's search takes longer than 0.3 s.
    let _bar =
        super::progress::wanted(false).then(|| super::progress::SearchBar::start(&mut session));
    let history = history_file();
    if let Some(h) = &history {
        let _ = editor.load_history(h);
    }
    println!(
        "spatula {} (seed {seed}). (current-world) is the kitchen. Tab completes; (help), ,help; Ctrl-D exits.",
        env!("CARGO_PKG_VERSION")
    );
    let mut buffer = String::new();
    let mut renders = 0;
    loop {
        let prompt = if buffer.is_empty() { PROMPT } else { CONTINUE };
        match editor.readline(prompt) {
            Ok(line) => {
                if buffer.is_empty() && line.trim_start().starts_with(',') {
                    let _ = editor.add_history_entry(line.trim_end());
                    commands::run(&mut session, &line, &mut renders);
                    names.borrow_mut().refresh_world(&mut session);
                    continue;
                }
                buffer.push_str(&line);
                buffer.push('\n');
                if !input_complete(&buffer) {
                    continue;
                }
                let input = std::mem::take(&mut buffer);
                if input.trim().is_empty() {
                    continue;
                }
                let _ = editor.add_history_entry(input.trim_end());
                evaluate(&mut session, &input);
                names.borrow_mut().refresh_world(&mut session);
            }
            Err(ReadlineError::Interrupted) => {
                buffer.clear();
                println!("(input cleared; Ctrl-D exits)");
            }
            Err(ReadlineError::Eof) => break,
            Err(e) => return Err(e.into()),
        }
    }
    if let Some(h) = &history {
        let _ = editor.save_history(h);
    }
    Ok(ExitCode::SUCCESS)
}

fn evaluate(session: &mut Session, input: &str) {
    match session.eval(input) {
        Ok(values) => {
            for v in values.iter().filter(|v| !v.is_void()) {
                println!("{}", v.readable());
            }
        }
        Err(e) if e.kind == EvalErrorKind::Interrupted => println!("interrupted"),
        // The message once, then the input's line with a caret where it went wrong.
        Err(e) => eprintln!("error: {}{}", e.message, e.snippets()),
    }
}

#[cfg(test)]
mod test {
    use super::input_complete;

    #[test]
    fn open_parentheses_continue_the_input() {
        assert!(input_complete("(+ 1 2)"));
        assert!(!input_complete("(define (f x)\n"));
        assert!(input_complete("(display \"(\")"));
        assert!(!input_complete("(display \"abc"));
        assert!(input_complete("(car '(1 2)) ; a comment with ("));
        assert!(input_complete("(char=? #\\( #\\()"));
        assert!(input_complete(""));
        assert!(input_complete("1 2)"));
    }
}
