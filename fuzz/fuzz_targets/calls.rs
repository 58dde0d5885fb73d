//! Structured Scheme: the input's bytes choose calls of spatula's vocabulary (every
//! recorded Rust function and every name the Scheme libraries provide, plus a few of the
//! library's forms) with arguments drawn from a pool of good and bad values (NaN and
//! infinite numbers, unknown names, malformed poses, worlds, cameras, designators,
//! procedures) and from nested calls. Mutated test files rarely get past the reader or the
//! first error; this reaches deep into the bindings with arguments of every kind.
//!
//! Checked after each input, in one long session with a 2 s time limit: the session still
//! answers, and the world the input started from (never handed to it) is unchanged, so no
//! function changed a world other than the copy it was given.
#![no_main]

use std::cell::RefCell;
use std::collections::VecDeque;
use std::io::Write;
use std::mem::ManuallyDrop;
use std::sync::Mutex;
use std::time::Duration;

use libfuzzer_sys::fuzz_target;
use spatula::lisp_bindings::{provided_names, signatures, SCHEME_LIBRARIES};
use spatula::Session;

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data");

/// Argument values. `w` is a fresh copy of the kitchen for each input; `v0`..`v3` are the
/// input's own variables (reset to `#f` before it runs).
fn atoms() -> Vec<String> {
    let mut a: Vec<String> = [
        "0", "1", "-1", "2", "7", "0.5", "-0.0", "3.14159", "1e-300", "1e300", "-1e300",
        "+nan.0", "+inf.0", "-inf.0", "100000000000000000000", "#t", "#f", "'()",
        "'cup-1", "'counter", "'pr2", "'left", "'right", "'any", "'floor", "'mondamin",
        "'bowl-1", "'spatula-1", "'plate-1", "'table", "'nope", "'mug", "'box",
        "'r_gripper_tool_frame", "'head_mount_kinect_rgb_optical_frame", "'torso_lift_joint",
        "'padding", "'seed", "'arm", "'threads", "'search", "'judge", "'final", "'parallel",
        "'relational", "'max-samples", "'collision", "'convex", "'triangles", "'joints",
        "'spatula-pr2", "\"\"", "\"out.png\"", "\"/nonexistent/x.png\"", "'(1 2 3)",
        "'((1 0.5 0.9) (0 0 0 1))", "'((0 0 0) (0 0 0 1))", "'((+nan.0 0 0) (0 0 0 1))",
        "'((1 2) (0 0 0))", "'((1 0.5 0.9) (0 0 0 0))", "'((torso_lift_joint . 0.2))",
        "'((torso_lift_joint . 9))", "'(on counter)", "'((on counter) (for cup-1))",
        "w", "(current-world)", "(world-copy w)", "(make-world)", "p", "cam", "cm", "d",
        "v0", "v1", "v2", "v3", "(lambda args #t)", "(lambda (x) x)", "(vector 1 2)",
        "(hash 'a 1)", "car", "(box-shape 0.1 0.1 0.1)", "(make-pose 1 0.5 0.9 0.3)",
        "(on 'counter)", "(reachable 'pr2 'left)", "(random-yaw)",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for f in ["wedge.obj", "arm.urdf", "loop.urdf", "empty.obj"] {
        a.push(format!("\"{DATA}/{f}\""));
    }
    a
}

/// Forms of the libraries with holes (`_`) for generated expressions.
const FORMS: &[&str] = &[
    "(a location ((on _) (for _)))",
    "(a location ((on counter) (for cup-1) (visible _) (in-reach _)))",
    "(a location ((to reach) (obj _)))",
    "(an object ((type _)))",
    "(an action ((type navigating) (target _)))",
    "(an action ((type picking-up) (object _) (arm _)))",
    "(run 1 (q) (reachableo _ 'pr2 q))",
    "(run* (q) (stableo _ q))",
    "(run 2 (q) (contacto _ 'counter q))",
    "(with-timeout _ _)",
    "(top-level (perform _))",
    "(with-handler (lambda (e) e) _)",
    "(next-solution _)",
    "(let ((x _)) (list x _))",
];

struct Input<'a> {
    data: &'a [u8],
    at: usize,
}

impl Input<'_> {
    fn byte(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }

    fn done(&self) -> bool {
        self.at >= self.data.len()
    }

    fn index(&mut self, n: usize) -> usize {
        let v = u16::from_le_bytes([self.byte(), self.byte()]) as usize;
        v % n
    }
}

struct Vocabulary {
    /// (name, required arguments, maximum or None for a rest argument)
    functions: Vec<(String, usize, Option<usize>)>,
    atoms: Vec<String>,
}

impl Vocabulary {
    fn new() -> Vocabulary {
        let mut functions: Vec<_> = signatures::all()
            .into_iter()
            .map(|(_, name, params)| {
                let (fixed, rest) = match params.split_once('.') {
                    Some((f, _)) => (f, true),
                    None => (params, false),
                };
                let words: Vec<&str> = fixed.split_whitespace().collect();
                let required = words.iter().filter(|w| !w.starts_with('[')).count();
                (name.to_string(), required, (!rest).then_some(words.len()))
            })
            .collect();
        for (_, _, source) in SCHEME_LIBRARIES {
            for name in provided_names(source) {
                // `defrel` defines a top-level name: it could redefine the harness's own
                // (`(defrel (world-copy w) 0)` did), which is Scheme, not a fault.
                if name == "defrel" {
                    continue;
                }
                if !functions.iter().any(|(n, _, _)| n == name) {
                    functions.push((name.to_string(), 0, Some(4)));
                }
            }
        }
        Vocabulary {
            functions,
            atoms: atoms(),
        }
    }

    fn expr(&self, input: &mut Input, depth: usize, out: &mut String) {
        let choice = input.byte();
        if depth >= 3 || input.done() || choice < 110 {
            out.push_str(&self.atoms[input.index(self.atoms.len())]);
        } else if choice < 125 {
            let form = FORMS[input.index(FORMS.len())];
            let mut parts = form.split('_');
            out.push_str(parts.next().unwrap_or(""));
            for part in parts {
                self.expr(input, depth + 1, out);
                out.push_str(part);
            }
        } else {
            let (name, required, max) = &self.functions[input.index(self.functions.len())];
            let n = match input.byte() % 8 {
                0 => required.saturating_sub(1),
                1 => required + max.map_or(3, |m| m - required) + 1,
                k => required + (k as usize % (max.map_or(3, |m| m - required) + 1)),
            };
            out.push('(');
            out.push_str(name);
            for _ in 0..n {
                out.push(' ');
                self.expr(input, depth + 1, out);
            }
            out.push(')');
        }
    }

    /// Up to six top-level statements, each `(define vK expr)` or an expression.
    fn program(&self, data: &[u8]) -> Vec<String> {
        let mut input = Input { data, at: 0 };
        let mut forms = Vec::new();
        while !input.done() && forms.len() < 6 {
            let mut s = String::new();
            let kind = input.byte();
            if kind % 3 == 0 {
                s.push_str(&format!("(define v{} ", kind % 4));
                self.expr(&mut input, 0, &mut s);
                s.push(')');
            } else {
                self.expr(&mut input, 0, &mut s);
            }
            forms.push(s);
        }
        forms
    }
}

const SETUP: &str = "
(define w0 (kitchen-world))
(define snapshot0 (world-snapshot w0))
(define p (make-pose 1.0 0.5 0.9))
(define cam (make-camera (make-pose 0.0 0.5 1.5)))
(define cm (make-costmap w0 (on 'counter)))
(define d (a location ((on counter) (for cup-1))))
";

const RESET: &str = "
(define w (world-copy w0))
(set-current-world! (world-copy w0))
(define v0 #f) (define v1 #f) (define v2 #f) (define v3 #f)
";

/// The last inputs' programs: a crash may need the session state earlier inputs left, so
/// an abort writes them (oldest first) to `calls-abort-PID.scm` in the working folder.
static HISTORY: Mutex<VecDeque<Vec<String>>> = Mutex::new(VecDeque::new());
const HISTORY_LEN: usize = 2000;

/// A panic spatula does not catch (or one that cannot unwind, which aborts) is written
/// down with the history before libFuzzer reports the abort; caught ones stay quiet.
fn hook(info: &std::panic::PanicHookInfo) {
    if spatula::panics::is_caught() && !format!("{info}").contains("cannot unwind") {
        // Caught panics are errors; but a second panic while unwinding aborts: keep a
        // note of every caught panic's message in case the next one is that.
        if let Ok(mut f) = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(format!("calls-panics-{}.txt", std::process::id()))
        {
            let _ = writeln!(f, "{info}");
        }
        return;
    }
    let Ok(mut f) = std::fs::File::create(format!("calls-abort-{}.scm", std::process::id())) else {
        return;
    };
    let _ = writeln!(f, ";; {info}");
    if let Ok(h) = HISTORY.try_lock() {
        for (k, forms) in h.iter().enumerate() {
            let _ = writeln!(f, ";; input {k}");
            for form in forms {
                let _ = writeln!(f, "{form}");
            }
        }
    }
}

thread_local! {
    // Never dropped: a Steel engine dropped while the thread's locals are torn down panics
    // (Steel's own thread-locals are gone by then), which is not an input's fault.
    static STATE: ManuallyDrop<RefCell<Option<(Session, Vocabulary)>>> =
        const { ManuallyDrop::new(RefCell::new(None)) };
}

fuzz_target!(|data: &[u8]| {
    STATE.with(|cell| {
        let mut cell = cell.borrow_mut();
        let (s, vocabulary) = cell.get_or_insert_with(|| {
            std::panic::set_hook(Box::new(hook));
            let mut s = Session::new().expect("a session");
            s.set_time_limit(Some(Duration::from_secs(2)));
            s.eval(SETUP).expect("the setup runs");
            (s, Vocabulary::new())
        });
        let forms = vocabulary.program(data);
        if std::env::var_os("CALLS_PRINT").is_some() {
            for f in &forms {
                eprintln!("{f}");
            }
        }
        if let Ok(mut h) = HISTORY.lock() {
            if h.len() == HISTORY_LEN {
                h.pop_front();
            }
            h.push_back(forms.clone());
        }
        s.eval(RESET).expect("the reset runs");
        for form in &forms {
            let _ = s.eval(form);
        }
        let v = s
            .eval("(list (+ 1 2) (equal? snapshot0 (world-snapshot w0)))")
            .expect("the session still answers");
        assert_eq!(
            v.last().map(|v| v.to_string()).as_deref(),
            Some("(3 #t)"),
            "after {forms:?}"
        );
    });
});
