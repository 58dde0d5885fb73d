//! How an evaluation failed: [`EvalError`], its kind, and how it prints.

/// What kind of failure an evaluation had.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EvalErrorKind {
    /// A Scheme error: a bad argument, an unknown name, a syntax error, `(error ...)`.
    Scheme,
    /// A panic caught at the boundary (a bug in spatula or Steel; the session survived).
    Panic,
    /// Interrupted through an [`Interrupter`](super::Interrupter) (Ctrl-C in the REPL).
    Interrupted,
    /// Past the session's time limit ([`Session::set_time_limit`](super::Session::set_time_limit)) or a `with-timeout`.
    TimedOut,
    /// Past the session's memory limit
    /// ([`Session::set_memory_limit`](super::Session::set_memory_limit)).
    MemoryLimit,
    /// The source file could not be read.
    Io,
}

/// A failed evaluation.
#[derive(Clone, Debug)]
pub struct EvalError {
    /// What kind of failure.
    pub kind: EvalErrorKind,
    /// The message alone, e.g. `stable?: no object `mgu` in the world; known: ...`.
    pub message: String,
    /// `file:line:col` of the failing expression in the user's source, when known (none
    /// when Steel places it only inside spatula's own libraries).
    pub location: Option<String>,
    /// The full report: message, location and the source line with a caret.
    pub report: String,
}

impl EvalError {
    /// What `spatula run` and the REPL print: `location: message`, then the places in the
    /// user's source the report shows, each once, without the message again (the lines of
    /// spatula's own Scheme libraries are its business, not the user's).
    pub fn printed(&self) -> String {
        format!("{self}{}", self.snippets())
    }

    /// The places in the user's source the report shows, each once, without the message:
    /// each on lines of its own after a newline (empty when there are none).
    pub fn snippets(&self) -> String {
        let mut out = String::new();
        let mut blocks: Vec<String> = Vec::new();
        let mut block = String::new();
        let stripped = self.report.replace(&self.message, "");
        for l in stripped.lines() {
            if l.starts_with("error[") || l.starts_with("note:") {
                blocks.push(std::mem::take(&mut block));
                continue;
            }
            block.push_str(l.trim_end());
            block.push('\n');
        }
        blocks.push(block);
        let mut shown: Vec<String> = Vec::new();
        for b in blocks {
            let b = b.trim_matches('\n').to_string();
            // Only the source snippets: a report without one is the message itself.
            let in_library = b.contains("┌─ spatula/") || b.contains("┌─ #%private");
            if b.contains('│') && !in_library && !shown.contains(&b) {
                shown.push(b);
            }
        }
        for b in shown {
            out.push('\n');
            out.push_str(&b);
        }
        out
    }
}

impl std::fmt::Display for EvalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.location {
            Some(l) => write!(f, "{l}: {}", self.message),
            None => write!(f, "{}", self.message),
        }
    }
}

impl std::error::Error for EvalError {}
