//! Tab completion for the REPL: the whole Scheme vocabulary (every documented name, every
//! registered function, the special forms), the REPL's `,` commands, and the object,
//! link and joint names of the current world (refreshed after every evaluation).

use std::cell::RefCell;
use std::collections::BTreeSet;
use std::rc::Rc;

use rustyline::completion::Completer;
use rustyline::highlight::Highlighter;
use rustyline::hint::Hinter;
use rustyline::validate::Validator;
use rustyline::{Context, Helper};
use spatula::lisp_bindings::{help, signatures};
use spatula::Session;

/// Scheme's own forms a plan writer types.
const SPECIAL_FORMS: &[&str] = &[
    "define",
    "lambda",
    "let",
    "let*",
    "letrec",
    "if",
    "cond",
    "else",
    "when",
    "unless",
    "begin",
    "quote",
    "set!",
    "and",
    "or",
    "list",
    "car",
    "cdr",
    "cons",
    "map",
    "for-each",
    "filter",
    "apply",
    "length",
    "reverse",
    "append",
    "assoc",
    "member",
    "equal?",
    "null?",
    "not",
    "display",
    "newline",
    "define-syntax",
    "syntax-rules",
];

/// Characters that end a word: completion works on the text after the last of them.
fn boundary(c: char) -> bool {
    c.is_whitespace() || "()[]'`\",".contains(c)
}

/// Where the word being typed at the end of `before` starts.
fn word_start(before: &str) -> usize {
    before
        .char_indices()
        .rev()
        .find(|(_, c)| boundary(*c))
        .map_or(0, |(i, c)| i + c.len_utf8())
}

/// The names completion offers.
#[derive(Default)]
pub struct Names {
    /// The vocabulary and the special forms, sorted.
    vocabulary: BTreeSet<String>,
    /// The current world's object, link and joint names.
    world: BTreeSet<String>,
}

impl Names {
    /// The vocabulary of a session (signatures are recorded once a session exists).
    pub fn new() -> Names {
        let mut vocabulary: BTreeSet<String> =
            SPECIAL_FORMS.iter().map(|s| s.to_string()).collect();
        vocabulary.extend(help::entries().iter().map(|e| e.name.clone()));
        vocabulary.extend(
            signatures::all()
                .into_iter()
                .filter(|(_, n, _)| !n.starts_with('%'))
                .map(|(_, n, _)| n.to_string()),
        );
        Names {
            vocabulary,
            world: BTreeSet::new(),
        }
    }

    /// Reads the current world's names from the session.
    pub fn refresh_world(&mut self, session: &mut Session) {
        const NAMES: &str = "(let ((w (current-world)))
           (append (object-names w)
                   (apply append (map (lambda (o) (if (robot? w o) (append (link-names w o) (joint-names w o)) '()))
                                      (object-names w)))))";
        if let Ok(v) = session.eval(NAMES) {
            if let Some(list) = v.last().and_then(|v| v.as_list()) {
                self.world = list.iter().filter_map(|n| n.as_str()).collect();
            }
        }
    }

    /// Completions of `word`: vocabulary first, then the world's names; `,` commands for
    /// a word starting with a comma at the start of the line.
    pub fn complete(&self, word: &str) -> Vec<String> {
        let mut out: Vec<String> = self
            .vocabulary
            .iter()
            .chain(self.world.iter())
            .filter(|n| n.starts_with(word))
            .cloned()
            .collect();
        out.dedup();
        out
    }
}

/// The rustyline helper: completion only (no hints, colours or validation).
pub struct ReplHelper(pub Rc<RefCell<Names>>);

impl Completer for ReplHelper {
    type Candidate = String;

    fn complete(
        &self,
        line: &str,
        pos: usize,
        _ctx: &Context<'_>,
    ) -> rustyline::Result<(usize, Vec<String>)> {
        let before = &line[..pos];
        if before.trim_start().starts_with(',') && !before.contains(char::is_whitespace) {
            let word = before.trim_start();
            let start = pos - word.len();
            let cmds = super::commands::NAMES
                .iter()
                .filter(|c| c.starts_with(word))
                .map(|c| c.to_string())
                .collect();
            return Ok((start, cmds));
        }
        let start = word_start(before);
        let word = &before[start..];
        if word.is_empty() {
            return Ok((pos, Vec::new()));
        }
        Ok((start, self.0.borrow().complete(word)))
    }
}

impl Hinter for ReplHelper {
    type Hint = String;
}
impl Highlighter for ReplHelper {}
impl Validator for ReplHelper {}
impl Helper for ReplHelper {}

#[cfg(test)]
mod test {
    use super::*;

    fn names() -> Names {
        let mut s = Session::new().unwrap();
        let mut n = Names::new();
        n.refresh_world(&mut s);
        n
    }

    #[test]
    fn every_documented_name_completes_from_its_first_letters() {
        let n = names();
        for e in help::entries() {
            let prefix: String = e.name.chars().take(3).collect();
            assert!(
                n.complete(&prefix).contains(&e.name),
                "{} does not complete from {prefix:?}",
                e.name
            );
        }
    }

    #[test]
    fn the_word_starts_after_a_paren_a_quote_or_a_space() {
        assert_eq!(word_start("(stable? w 'cu"), 12);
        assert_eq!(word_start("(stab"), 1);
        assert_eq!(word_start("stab"), 0);
        assert_eq!(word_start("(pose w \"x"), 9);
        assert_eq!(word_start("(f "), 3);
    }

    #[test]
    fn world_objects_links_and_joints_complete() {
        let n = names();
        assert_eq!(n.complete("cup-"), vec!["cup-1".to_string()]);
        assert!(n
            .complete("r_gripper_to")
            .contains(&"r_gripper_tool_frame".to_string()));
        assert!(n
            .complete("torso_lift_j")
            .contains(&"torso_lift_joint".to_string()));
        assert!(n.complete("stable").contains(&"stable?".to_string()));
        assert!(n.complete("zzz").is_empty());
    }

    #[test]
    fn a_new_object_completes_after_the_world_changes() {
        let mut s = Session::new().unwrap();
        let mut n = Names::new();
        n.refresh_world(&mut s);
        assert!(n.complete("mug-").is_empty());
        s.eval("(set-current-world! (assert-object (current-world) 'mug 'mug-7 (make-pose -0.55 0.75 0.75)))")
            .unwrap();
        n.refresh_world(&mut s);
        assert_eq!(n.complete("mug-"), vec!["mug-7".to_string()]);
    }
}
