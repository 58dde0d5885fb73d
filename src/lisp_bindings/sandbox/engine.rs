//! How a sandboxed engine is made: Steel's sandboxed kernel, its machine-reaching modules
//! emptied, every name that still reaches the machine refused (in the globals and the
//! builtin modules), `require` kept off the disk, and `spatula/sandbox`'s checking `eval`
//! and constructors in place of Steel's.

use std::sync::{Arc, OnceLock};

use steel::rerrs::{ErrorKind, SteelErr};
use steel::rvals::SteelVal;
use steel::steel_vm::builtin::BuiltInModule;
use steel::steel_vm::engine::Engine;

/// Steel functions a sandboxed engine still binds that reach the machine or the engine's
/// insides, refused by name (besides every function of `steel/process` and `steel/git`).
pub const REFUSED: &[&str] = &[
    // The environment and the command line.
    "env-var",
    "maybe-get-env-var",
    "set-env-var!",
    "command-line",
    "current-os!",
    "steel-home-location",
    // Files (Steel's sandboxed ports refuse, some with a wrong arity).
    "open-input-file",
    "open-output-file",
    "with-output-to-file",
    "with-input-from-file",
    "call-with-output-file",
    "call-with-input-file",
    "load",
    "emit-expanded",
    "load-expanded",
    "read-to-string",
    "stdin",
    "current-input-port",
    "current-directory",
    "change-current-directory!",
    // Engines inside the engine, code from strings and bytes, modules by value.
    "Engine::new",
    "Engine::clone",
    "Engine::add-module",
    "Engine::modules->list",
    "Engine::raise_error",
    "run!",
    "eval!",
    "eval-string",
    "#%expand",
    "expand!",
    "serialize-value",
    "deserialize-value",
    "serialized->bytes",
    "bytes->serialized",
    "%list-modules!",
    "%module-get%",
    "%#maybe-module-get",
    "load-from-module!",
    "%module/lookup-function",
    "#%build-dylib",
    "#%get-dylib",
    "debug-globals",
    "breakpoint!",
    "inspect",
    "memory-address",
    // Waits no time limit can end.
    "time/sleep-ms",
    "lock-acquire!",
    "channel/recv",
    "receivers-select",
    "thread-join!",
    "spawn-native-thread",
];

/// The network functions of Steel's TCP and HTTP modules, which a sandboxed engine does
/// not register: bound to a refusal anyway, so that a plan reaching for the network is told
/// why rather than that the name is unknown.
const NETWORK: &[&str] = &[
    "tcp-connect",
    "tcp-listen",
    "tcp-accept",
    "tcp-accept-with-addr",
    "tcp-stream-reader",
    "tcp-stream-writer",
    "tcp-stream-buffered-reader",
    "download-file!",
];

/// Steel modules a sandboxed session replaces by empty ones.
const EMPTIED: &[&str] = &[
    "steel/process",
    "steel/git",
    "steel/tcp",
    "steel/http",
    "steel/polling",
];

/// A sandboxed Steel engine with its machine-reaching modules emptied and `require` kept
/// off the disk; [`refuse_globals`] finishes it once the libraries are compiled.
pub(in crate::lisp_bindings) fn engine() -> Engine {
    let mut engine = Engine::new_sandboxed();
    REFUSED_NAMES.get_or_init(|| {
        let mut names: Vec<String> = REFUSED
            .iter()
            .chain(NETWORK)
            .map(|s| s.to_string())
            .collect();
        for m in ["steel/process", "steel/git"] {
            if let Some(module) = engine.builtin_modules().get(m) {
                let mut more = module.names();
                more.sort();
                names.extend(more);
            }
        }
        names.sort();
        names.dedup();
        names
    });
    for name in EMPTIED {
        engine.register_module(BuiltInModule::new(*name));
    }
    engine.register_source_module_resolver(NoDisk);
    engine.register_steel_module("spatula/sandbox".to_string(), MODULE.to_string());
    engine
}

static REFUSED_NAMES: OnceLock<Vec<String>> = OnceLock::new();

/// Every name a sandboxed session refuses: [`REFUSED`], the network's, and the functions of
/// Steel's process and git modules (empty until the first sandboxed engine is made).
pub fn refused_names() -> &'static [String] {
    REFUSED_NAMES.get().map_or(&[], |v| v.as_slice())
}

/// The module a sandboxed template requires once the libraries are compiled: `eval`
/// checks its datum first, and the constructors that take a size check it against the
/// memory limit before one allocation the watchdog could not stop (the real ones captured,
/// out of reach of plan text). A module, so that its errors are placed at the user's form.
const MODULE: &str = "
(require-builtin spatula/base)
(provide eval make-vector make-string make-bytes range make-immutable-vector range-vec expt
         string-replace read-line read-char peek-char read-byte read-u8 peek-byte peek-u8
         read-bytes read-bytevector read-port-to-string read-port-to-bytes
         hash hash-insert hash-ref hash-try-get hash-get hash-contains? hashset hashset-insert hashset-contains?)
(define eval (let ((real #%prim.eval)) (lambda (form) (%sandbox-check-datum form) (real form))))
(define make-vector (let ((real #%prim.make-vector)) (lambda args (%sandbox-check-size 'make-vector args) (apply real args))))
(define make-string (let ((real #%prim.make-string)) (lambda args (%sandbox-check-size 'make-string args) (apply real args))))
(define make-bytes (let ((real #%prim.make-bytes)) (lambda args (%sandbox-check-size 'make-bytes args) (apply real args))))
(define range (let ((real #%prim.range)) (lambda args (%sandbox-check-size 'range args) (apply real args))))
(define make-immutable-vector (let ((real #%prim.make-immutable-vector)) (lambda args (%sandbox-check-size 'make-immutable-vector args) (apply real args))))
(define range-vec (let ((real #%prim.range-vec)) (lambda args (%sandbox-check-size 'range-vec args) (apply real args))))
(define expt (let ((real #%prim.expt)) (lambda args (%sandbox-check-size 'expt args) (apply real args))))
(define string-replace (let ((real #%prim.string-replace)) (lambda args (%sandbox-check-size 'string-replace args) (apply real args))))
(define (no-stdin name)
  (raise-error (string-append (symbol->string name) \": a sandboxed session has no standard input; give it a port (open-input-string ...)\")))
(define (read-line . a) (if (null? a) (no-stdin 'read-line) (#%read-line (car a))))
(define (read-char . a) (if (null? a) (no-stdin 'read-char) (#%read-char (car a))))
(define (peek-char . a) (if (null? a) (no-stdin 'peek-char) (#%peek-char (car a))))
(define (read-byte . a) (if (null? a) (no-stdin 'read-byte) (#%read-byte (car a))))
(define read-u8 read-byte)
(define (peek-byte . a) (if (null? a) (no-stdin 'peek-byte) (#%peek-byte (car a))))
(define peek-u8 peek-byte)
(define (read-port-to-string . a) (if (null? a) (no-stdin 'read-port-to-string) (#%read-port-to-string (car a))))
(define (read-port-to-bytes . a) (if (null? a) (no-stdin 'read-port-to-bytes) (#%read-port-to-bytes (car a))))
(define (read-bytes amt . a)
  (%sandbox-check-size 'make-bytes (list amt))
  (if (null? a) (no-stdin 'read-bytes) (#%read-bytes amt (car a))))
(define read-bytevector read-bytes)
(define hash (let ((real #%prim.hash)) (lambda args (%sandbox-check-depth 'hash args) (apply real args))))
(define hash-insert (let ((real #%prim.hash-insert)) (lambda args (%sandbox-check-depth 'hash-insert args) (apply real args))))
(define hash-ref (let ((real #%prim.hash-ref)) (lambda args (%sandbox-check-depth 'hash-ref args) (apply real args))))
(define hash-try-get (let ((real #%prim.hash-try-get)) (lambda args (%sandbox-check-depth 'hash-try-get args) (apply real args))))
(define hash-get (let ((real #%prim.hash-get)) (lambda args (%sandbox-check-depth 'hash-get args) (apply real args))))
(define hash-contains? (let ((real #%prim.hash-contains?)) (lambda args (%sandbox-check-depth 'hash-contains? args) (apply real args))))
(define hashset (let ((real #%prim.hashset)) (lambda args (%sandbox-check-depth 'hashset args) (apply real args))))
(define hashset-insert (let ((real #%prim.hashset-insert)) (lambda args (%sandbox-check-depth 'hashset-insert args) (apply real args))))
(define hashset-contains? (let ((real #%prim.hashset-contains?)) (lambda args (%sandbox-check-depth 'hashset-contains? args) (apply real args))))
";

/// What a sandboxed template runs once the libraries are compiled.
pub(in crate::lisp_bindings) const PRELUDE: &str = "(require \"spatula/sandbox\")";

/// The functions [`MODULE`] wraps: their `#%prim.` names are bound to the wrappers too.
const WRAPPED: &[&str] = &[
    "eval",
    "make-vector",
    "make-string",
    "make-bytes",
    "range",
    "make-immutable-vector",
    "range-vec",
    "expt",
    "string-replace",
    "hash",
    "hash-insert",
    "hash-ref",
    "hash-try-get",
    "hash-get",
    "hash-contains?",
    "hashset",
    "hashset-insert",
    "hashset-contains?",
];

/// Resolves every module name Steel and spatula do not have to nothing: such a `require`
/// fails instead of reading a file.
struct NoDisk;

impl steel::compiler::modules::SourceModuleResolver for NoDisk {
    fn resolve(&self, _key: &str) -> Option<String> {
        None
    }
    fn exists(&self, _key: &str) -> bool {
        true
    }
}

/// Binds each refused name the engine has (and its `#%prim.` twin) to a function that
/// refuses, naming itself, in the globals and in the builtin modules, and the `#%prim.`
/// names of what [`MODULE`] wraps to the wrappers. Code compiled before (Steel's prelude,
/// spatula's libraries) keeps what it was compiled against.
pub(in crate::lisp_bindings) fn refuse_globals(engine: &mut Engine) {
    for n in refused_names() {
        for name in [n.clone(), format!("#%prim.{n}")] {
            if engine.global_exists(&name) {
                engine.register_value(&name, refusal(n));
            }
        }
    }
    for n in NETWORK {
        engine.register_value(n, refusal(n));
    }
    // The builtin modules keep the real functions for code that requires them (Steel's
    // own source modules, `(require "steel/serde")`): a copy of each with its refused
    // names refusing takes its place.
    let refused: std::collections::HashSet<&str> =
        refused_names().iter().map(String::as_str).collect();
    let modules: Vec<BuiltInModule> = engine
        .builtin_modules()
        .inner()
        .values()
        .filter(|m| m.names().iter().any(|n| refused.contains(n.as_str())))
        .cloned()
        .collect();
    for m in modules {
        let mut copy = BuiltInModule::new(m.name().to_string());
        let values: Vec<(String, SteelVal)> = m
            .inner_map()
            .iter()
            .map(|(k, v)| (k.to_string(), v.clone()))
            .collect();
        for (k, v) in values {
            let v = if refused.contains(k.as_str()) {
                refusal(&k)
            } else {
                v
            };
            copy.register_value(&k, v);
        }
        engine.register_module(copy);
    }
    for name in WRAPPED {
        if let Ok(f) = engine.extract_value(name) {
            engine.register_value(&format!("#%prim.{name}"), f);
        }
    }
}

fn refusal(name: &str) -> SteelVal {
    let message = format!(
        "{name} is not available in a sandboxed session: it reaches the machine (files, processes, the environment) or the engine itself"
    );
    let function = move |_: &[SteelVal]| -> Result<SteelVal, SteelErr> {
        Err(SteelErr::new(ErrorKind::Generic, message.clone()))
    };
    SteelVal::anonymous_boxed_function(Arc::new(function))
}

/// How deep a value a sandboxed session hashes may nest: Steel hashes keys recursively,
/// and a list nested a million deep overflows the machine's stack there.
const MAX_HASHED_DEPTH: usize = 500;

/// Refuses `(name args ...)` of a hashing function whose arguments nest deeper than
/// [`MAX_HASHED_DEPTH`].
pub(crate) fn check_depth(name: &str, args: &[SteelVal]) -> Result<(), String> {
    fn deeper(v: &SteelVal, left: usize) -> bool {
        if left == 0 {
            return true;
        }
        match v {
            SteelVal::ListV(items) => items.iter().any(|x| deeper(x, left - 1)),
            SteelVal::VectorV(items) => items.iter().any(|x| deeper(x, left - 1)),
            SteelVal::Pair(p) => deeper(p.car_ref(), left - 1) || deeper(p.cdr_ref(), left - 1),
            _ => false,
        }
    }
    if args.iter().any(|a| deeper(a, MAX_HASHED_DEPTH)) {
        return Err(format!(
            "{name}: a key nested deeper than {MAX_HASHED_DEPTH} levels; a sandboxed session hashes none (it would overflow the stack)"
        ));
    }
    Ok(())
}

/// The largest integer `expt` makes in a sandboxed session, bytes: one native call that
/// cannot be interrupted, whose time grows faster than its size.
const MAX_EXPT_BYTES: u64 = 1 << 20;

/// `(expt b e)` of exact integers: refused when the result would take more than
/// [`MAX_EXPT_BYTES`] (about `e * log2 |b|` bits); a bignum base to an exponent over 64 too.
fn check_expt(args: &[SteelVal], _budget: u64) -> Result<(), String> {
    let (Some(b), Some(SteelVal::IntV(e))) = (args.first(), args.get(1)) else {
        return Ok(());
    };
    let bits_per = match b {
        SteelVal::IntV(b) if b.unsigned_abs() < 2 => return Ok(()),
        SteelVal::IntV(b) => 64 - b.unsigned_abs().leading_zeros() as u64,
        SteelVal::BigNum(_) if *e > 64 => {
            return Err(format!(
                "expt: a big integer to the power {e}; a sandboxed session makes integers of at most {MAX_EXPT_BYTES} bytes"
            ))
        }
        _ => return Ok(()),
    };
    let bytes = (*e).max(0) as u64 * bits_per / 8;
    if bytes > MAX_EXPT_BYTES {
        return Err(format!(
            "expt: the result would take {bytes} bytes; a sandboxed session makes integers of at most {MAX_EXPT_BYTES} bytes"
        ));
    }
    Ok(())
}

/// `(string-replace s from to)`: refused when the result could take more than `budget`.
fn check_replace(args: &[SteelVal], budget: u64) -> Result<(), String> {
    let len = |v: Option<&SteelVal>| match v {
        Some(SteelVal::StringV(s)) => Some(s.len() as u64),
        _ => None,
    };
    let (Some(s), Some(from), Some(to)) = (len(args.first()), len(args.get(1)), len(args.get(2)))
    else {
        return Ok(());
    };
    let bytes = s + (s / from.max(1) + 1).saturating_mul(to);
    if bytes > budget {
        return Err(format!(
            "string-replace: the result could take {} MB; a sandboxed session makes at most {} MB at once (its memory limit)",
            bytes >> 20,
            budget >> 20
        ));
    }
    Ok(())
}

/// Refuses `(name args ...)` of a size-taking constructor that would allocate more than
/// `budget` bytes at once: `(make-vector n ...)` 16 bytes an element, `(range [a] b)` 32,
/// `(make-string n ...)` 4 and `(make-bytes n ...)` 1.
pub(crate) fn check_size(name: &str, args: &[SteelVal], budget: u64) -> Result<(), String> {
    let int = |v: &SteelVal| match v {
        SteelVal::IntV(n) => Some(*n as i64),
        _ => None,
    };
    if name == "expt" {
        return check_expt(args, budget);
    }
    if name == "string-replace" {
        return check_replace(args, budget);
    }
    let (count, per) = match name {
        "range" | "range-vec" => match args {
            [n] => (int(n), 32),
            [a, b, ..] => (int(b).zip(int(a)).map(|(b, a)| b - a), 32),
            _ => (None, 32),
        },
        "make-string" => (args.first().and_then(int), 4),
        "make-bytes" => (args.first().and_then(int), 1),
        _ => (args.first().and_then(int), 16),
    };
    let Some(n) = count.filter(|n| *n > 0) else {
        return Ok(()); // The function's own check says what is wrong.
    };
    let bytes = (n as u64).saturating_mul(per);
    if bytes > budget {
        return Err(format!(
            "{name}: {n} elements would take {} MB at once; a sandboxed session makes at most {} MB in one allocation (its memory limit)",
            bytes >> 20,
            budget >> 20
        ));
    }
    Ok(())
}
