//! A session for plan text you did not write ([`Session::sandboxed`](super::Session::sandboxed)):
//! the whole spatula vocabulary, none of the machine.
//!
//! What it takes away, and where:
//!
//! - **Steel's machine-reaching functions.** The engine is Steel's sandboxed one (no file
//!   system module, file ports that refuse, no TCP, HTTP or polling). What that engine still
//!   binds (processes, environment variables, nested engines, `load`, code from bytes, any
//!   module's values, blocking reads of standard input) is bound, once the libraries are
//!   compiled, to a function that refuses with its name ([`REFUSED`] and the names of
//!   Steel's process and git modules); those modules are replaced by empty ones.
//! - **`require` of files.** Modules resolve to Steel's and spatula's own; any other name is
//!   refused instead of read from disk.
//! - **What runs at compile time.** Procedural macros (`defmacro`, `begin-for-syntax`,
//!   `define-syntax` with anything but `syntax-rules`) would run in Steel's macro engine,
//!   which keeps every module; reserved identifiers (`#%prim.x`, Steel's mangled module
//!   names) would reach the real functions. [`check_source`] refuses both in the text
//!   before it is compiled, and nests and sizes past [`MAX_DEPTH`] and
//!   [`MAX_SOURCE_BYTES`], since compiling cannot be interrupted. `eval` checks its datum
//!   by the same rules ([`check_datum`]).
//! - **spatula's own files.** Natives that write files (pictures, `set-render-dir!`)
//!   refuse; those that read (URDFs, meshes, `set-package-path!`) read only under the
//!   directories the embedder allows ([`Sandbox::allow_reading`]), and URDFs find their
//!   meshes only there (no environment variables).

use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};
use std::time::Duration;

use steel::rerrs::{ErrorKind, SteelErr};
use steel::rvals::SteelVal;
use steel::steel_vm::builtin::BuiltInModule;
use steel::steel_vm::engine::Engine;

/// What a sandboxed session may read (the directories whose URDFs and meshes it may load;
/// nothing else is read, nothing is written) and its bounds. Made by the embedder, never by
/// plan text.
#[derive(Clone, Debug, PartialEq)]
pub struct Sandbox {
    readable: Vec<PathBuf>,
    time_limit: Option<Duration>,
    memory_limit: Option<u64>,
    max_samples: u64,
    max_pixels: u64,
}

/// A sandboxed evaluation's time limit unless the embedder sets another.
pub const DEFAULT_TIME_LIMIT: Duration = Duration::from_secs(60);
/// A sandboxed evaluation's memory limit unless the embedder sets another, bytes (1 GiB).
pub const DEFAULT_MEMORY_LIMIT: u64 = 1 << 30;
/// The most candidates one designator search of a sandboxed session draws, unless the
/// embedder sets another.
pub const DEFAULT_MAX_SAMPLES: u64 = 100_000;
/// The most pixels a camera of a sandboxed session has (2048 x 2048), unless the embedder
/// sets another.
pub const DEFAULT_MAX_PIXELS: u64 = 2048 * 2048;
/// The most a sandbox allows: what any camera may have (8192 x 8192).
pub const MAX_PIXELS_LIMIT: u64 = 8192 * 8192;
/// The largest `max_samples` a sandbox takes.
pub const MAX_SAMPLES_LIMIT: u64 = 1_000_000_000;
/// The longest time limit a sandbox takes (a day).
pub const TIME_LIMIT_LIMIT: Duration = Duration::from_secs(86_400);

impl Default for Sandbox {
    fn default() -> Self {
        Sandbox {
            readable: Vec::new(),
            time_limit: Some(DEFAULT_TIME_LIMIT),
            memory_limit: Some(DEFAULT_MEMORY_LIMIT),
            max_samples: DEFAULT_MAX_SAMPLES,
            max_pixels: DEFAULT_MAX_PIXELS,
        }
    }
}

impl Sandbox {
    /// A sandbox that reads nothing from disk (the shipped robots and the kitchen are built
    /// in), with the default bounds: 60 s and 1 GiB an evaluation, 100,000 candidates a
    /// designator search, 2048 x 2048 pixels a camera.
    pub fn new() -> Sandbox {
        Sandbox::default()
    }

    /// Each evaluation's time limit (`None`: none). Fails outside (0, 1 day].
    pub fn with_time_limit(mut self, limit: Option<Duration>) -> Result<Sandbox, String> {
        if let Some(l) = limit {
            if l.is_zero() || l > TIME_LIMIT_LIMIT {
                return Err(format!(
                    "a time limit of {} s: it must be more than 0 and at most {} s (a day), or none",
                    l.as_secs_f64(),
                    TIME_LIMIT_LIMIT.as_secs()
                ));
            }
        }
        self.time_limit = limit;
        Ok(self)
    }

    /// Each evaluation's memory limit, bytes (`None`: none); it holds where the program
    /// counts allocations ([`crate::memory::CountingAllocator`]). Fails outside 1 MiB to
    /// 1 TiB.
    pub fn with_memory_limit(mut self, bytes: Option<u64>) -> Result<Sandbox, String> {
        if let Some(b) = bytes {
            crate::memory::check_limit(b)?;
        }
        self.memory_limit = bytes;
        Ok(self)
    }

    /// The most candidates one designator search draws (`max-samples` is refused above
    /// it). Fails outside 1 to 10^9.
    pub fn with_max_samples(mut self, n: u64) -> Result<Sandbox, String> {
        if !(1..=MAX_SAMPLES_LIMIT).contains(&n) {
            return Err(format!(
                "a sandbox's max-samples of {n}: it must be from 1 to {MAX_SAMPLES_LIMIT}"
            ));
        }
        self.max_samples = n;
        Ok(self)
    }

    /// The most pixels a camera (and so a render) has. Fails outside 1 to 8192 x 8192.
    pub fn with_max_pixels(mut self, n: u64) -> Result<Sandbox, String> {
        if !(1..=MAX_PIXELS_LIMIT).contains(&n) {
            return Err(format!(
                "a sandbox's max-pixels of {n}: it must be from 1 to {MAX_PIXELS_LIMIT} (8192 x 8192)"
            ));
        }
        self.max_pixels = n;
        Ok(self)
    }

    /// The most pixels a camera has.
    pub fn max_pixels(&self) -> u64 {
        self.max_pixels
    }

    /// Refuses a camera of more than [`Sandbox::max_pixels`] pixels.
    pub(crate) fn check_pixels(&self, fname: &str, width: u32, height: u32) -> Result<(), String> {
        let n = width as u64 * height as u64;
        if n > self.max_pixels {
            return Err(format!(
                "{fname}: a {width} x {height} camera has {n} pixels; a sandboxed session renders at most {} (Sandbox::with_max_pixels)",
                self.max_pixels
            ));
        }
        Ok(())
    }

    /// Each evaluation's time limit.
    pub fn time_limit(&self) -> Option<Duration> {
        self.time_limit
    }

    /// Each evaluation's memory limit, bytes.
    pub fn memory_limit(&self) -> Option<u64> {
        self.memory_limit
    }

    /// The most candidates one designator search draws.
    pub fn max_samples(&self) -> u64 {
        self.max_samples
    }

    /// Refuses a search of more than [`Sandbox::max_samples`] candidates.
    pub(crate) fn check_samples(&self, fname: &str, n: u64) -> Result<(), String> {
        if n > self.max_samples {
            return Err(format!(
                "{fname}: max-samples is {n}; a sandboxed session searches at most {} candidates per designator (Sandbox::with_max_samples)",
                self.max_samples
            ));
        }
        Ok(())
    }

    /// Lets the session read URDFs and meshes under `dir` (and its subdirectories). Fails
    /// when `dir` is not a directory.
    pub fn allow_reading(mut self, dir: impl AsRef<Path>) -> Result<Sandbox, String> {
        let dir = dir.as_ref();
        let real = dir
            .canonicalize()
            .ok()
            .filter(|d| d.is_dir())
            .ok_or_else(|| {
                format!(
                    "{} is not a directory; a sandbox reads under existing directories",
                    dir.display()
                )
            })?;
        if !self.readable.contains(&real) {
            self.readable.push(real);
        }
        Ok(self)
    }

    /// The directories it reads under, resolved.
    pub fn readable(&self) -> &[PathBuf] {
        &self.readable
    }

    /// `path`, resolved, if it lies under a readable directory; else the error `fname`
    /// raises.
    pub(crate) fn check_read(&self, fname: &str, path: &Path) -> Result<PathBuf, String> {
        let Ok(real) = path.canonicalize() else {
            return Err(format!(
                "{fname}: {} does not exist ({})",
                path.display(),
                self.describe_readable()
            ));
        };
        match real {
            p if self.readable.iter().any(|d| p.starts_with(d)) => Ok(p),
            _ => Err(format!(
                "{fname}: {} is outside what this sandboxed session may read ({})",
                path.display(),
                self.describe_readable()
            )),
        }
    }

    fn describe_readable(&self) -> String {
        if self.readable.is_empty() {
            "it may read no files".to_string()
        } else {
            format!(
                "it may read the files under {}",
                self.readable
                    .iter()
                    .map(|d| d.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        }
    }
}

/// The error of a native that would write a file in a sandboxed session.
pub(crate) fn no_writes(fname: &str) -> String {
    format!("{fname}: a sandboxed session writes no files")
}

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

/// Words that run code at compile time, or name what a plan may not reach, refused in the
/// text of a sandboxed session.
const REFUSED_WORDS: &[&str] = &[
    "defmacro",
    "begin-for-syntax",
    "for-syntax",
    "syntax-case",
    "let-syntax",
    "letrec-syntax",
    "define-syntax-rule",
    "require-builtin",
    "quote-syntax",
    "syntax",
    "quasisyntax",
];

/// The deepest nesting of parentheses a sandboxed text may have (Steel's compiler recurses
/// on the machine's stack).
pub const MAX_DEPTH: usize = 256;

/// The largest text a sandboxed session compiles at once, bytes.
pub const MAX_SOURCE_BYTES: usize = 4 << 20;

/// A sandboxed Steel engine with its machine-reaching modules emptied and `require` kept
/// off the disk; [`refuse_globals`] finishes it once the libraries are compiled.
pub(super) fn engine() -> Engine {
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
pub(super) const MODULE: &str = "
(require-builtin spatula/base)
(provide eval make-vector make-string make-bytes range)
(define eval (let ((real #%prim.eval)) (lambda (form) (%sandbox-check-datum form) (real form))))
(define make-vector (let ((real #%prim.make-vector)) (lambda args (%sandbox-check-size 'make-vector args) (apply real args))))
(define make-string (let ((real #%prim.make-string)) (lambda args (%sandbox-check-size 'make-string args) (apply real args))))
(define make-bytes (let ((real #%prim.make-bytes)) (lambda args (%sandbox-check-size 'make-bytes args) (apply real args))))
(define range (let ((real #%prim.range)) (lambda args (%sandbox-check-size 'range args) (apply real args))))
";

/// What a sandboxed template runs once the libraries are compiled.
pub(super) const PRELUDE: &str = "(require \"spatula/sandbox\")";

/// The functions [`MODULE`] wraps: their `#%prim.` names are bound to the wrappers too.
const WRAPPED: &[&str] = &["eval", "make-vector", "make-string", "make-bytes", "range"];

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
pub(super) fn refuse_globals(engine: &mut Engine) {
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

/// Refuses `(name args ...)` of a size-taking constructor that would allocate more than
/// `budget` bytes at once: `(make-vector n ...)` 16 bytes an element, `(range [a] b)` 32,
/// `(make-string n ...)` 4 and `(make-bytes n ...)` 1.
pub(crate) fn check_size(name: &str, args: &[SteelVal], budget: u64) -> Result<(), String> {
    let int = |v: &SteelVal| match v {
        SteelVal::IntV(n) => Some(*n as i64),
        _ => None,
    };
    let (count, per) = match name {
        "range" => match args {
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

/// Why `word` may not appear in a sandboxed text, if it may not.
fn refused_word(word: &str) -> Option<String> {
    let reserved = word.contains("#%")
        || word.starts_with("##")
        || word.starts_with('|')
        || word.contains("__%#__")
        || word.starts_with("__module-")
        || word.starts_with("%-builtin-module-")
        || word.starts_with("%sandbox-");
    if reserved {
        return Some(format!(
            "`{word}` is a name reserved to Steel and spatula; a sandboxed session does not let plan text use it"
        ));
    }
    if REFUSED_WORDS.contains(&word) {
        return Some(format!(
            "`{word}` runs code while the text is compiled, or reaches modules directly; a sandboxed session allows macros by `define-syntax` with `syntax-rules` only"
        ));
    }
    None
}

/// One token of Scheme text, as far as the gate needs to know.
#[derive(Debug, PartialEq)]
enum Token<'a> {
    Open,
    Close,
    /// A symbol, number or other atom, as written.
    Word(&'a str),
    /// A `#` form other than `#t`/`#f`, a character, a vector or a keyword.
    Hash(&'a str),
    /// A string or a character: nothing in it is code.
    Literal,
}

fn is_delimiter(c: char) -> bool {
    c.is_whitespace() || "()[]{}\";'`,".contains(c)
}

/// The tokens of `text`, comments dropped; `Err` on an unterminated string or comment.
fn tokens(text: &str) -> Result<Vec<Token<'_>>, String> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let word_end = |from: usize| {
        text[from..]
            .char_indices()
            .find(|(_, c)| is_delimiter(*c))
            .map_or(text.len(), |(k, _)| from + k)
    };
    while i < b.len() {
        let c = text[i..].chars().next().expect("a char");
        match c {
            _ if c.is_whitespace() => i += c.len_utf8(),
            '(' | '[' | '{' => {
                out.push(Token::Open);
                i += 1;
            }
            ')' | ']' | '}' => {
                out.push(Token::Close);
                i += 1;
            }
            '\'' | '`' | ',' => i += 1,
            ';' => i = text[i..].find('\n').map_or(b.len(), |k| i + k),
            '"' => {
                let mut j = i + 1;
                loop {
                    match b.get(j) {
                        None => return Err("a string is not closed".to_string()),
                        Some(b'\\') => j += 2,
                        Some(b'"') => break,
                        Some(_) => j += 1,
                    }
                }
                out.push(Token::Literal);
                i = j + 1;
            }
            '#' => {
                let rest = &text[i..];
                if rest.starts_with("#|") {
                    let end = rest
                        .find("|#")
                        .ok_or_else(|| "a #| comment is not closed".to_string())?;
                    i += end + 2;
                } else if let Some(ch) = rest.strip_prefix("#\\") {
                    // A character: `#\a`, `#\(`, `#\space`.
                    let start = i + 2 + ch.chars().next().map_or(0, char::len_utf8);
                    out.push(Token::Literal);
                    i = word_end(start).max(start);
                } else if rest.starts_with("#;") {
                    // A datum comment: its datum is checked like any other.
                    i += 2;
                } else if rest.starts_with("#(") {
                    // A vector: its parenthesis follows.
                    i += 1;
                } else {
                    // `#'x`, `#`x`, `#,x`, `#,@x`: syntax quotes, named with what they quote.
                    let quote = ["#,@", "#'", "#`", "#,"]
                        .iter()
                        .find(|q| rest.starts_with(**q));
                    let end = match quote {
                        Some(q) => word_end(i + q.len()).max(i + q.len()),
                        None => word_end(i + 1).max(i + 1),
                    };
                    let word = &text[i..end];
                    let plain = matches!(word, "#t" | "#f" | "#true" | "#false")
                        || word.starts_with("#:")
                        || word.starts_with("#u8");
                    out.push(if plain {
                        Token::Literal
                    } else {
                        Token::Hash(word)
                    });
                    i = end;
                }
            }
            _ => {
                let end = word_end(i);
                out.push(Token::Word(&text[i..end]));
                i = end;
            }
        }
    }
    Ok(out)
}

/// Checks plan text for a sandboxed session before it is compiled: the message says what
/// it may not contain and where it stops.
pub fn check_source(text: &str) -> Result<(), String> {
    if text.len() > MAX_SOURCE_BYTES {
        return Err(format!(
            "the text is {} bytes; a sandboxed session compiles at most {MAX_SOURCE_BYTES} at once",
            text.len()
        ));
    }
    let tokens = tokens(text)?;
    let mut depth = 0usize;
    for (k, t) in tokens.iter().enumerate() {
        match t {
            Token::Open => {
                depth += 1;
                if depth > MAX_DEPTH {
                    return Err(format!(
                        "the text nests deeper than {MAX_DEPTH} parentheses; a sandboxed session compiles no deeper"
                    ));
                }
            }
            Token::Close => depth = depth.saturating_sub(1),
            Token::Hash(w) => {
                return Err(format!(
                    "`{w}` is not allowed in a sandboxed session (of `#` forms it reads #t, #f, characters, vectors, bytevectors and keywords)"
                ))
            }
            Token::Word(w) => {
                if let Some(why) = refused_word(w) {
                    return Err(why);
                }
                // A macro is defined only by a top-level `(define-syntax name (syntax-rules
                // ...))`: a `define-syntax` a macro expands to would be expanded by Steel's
                // macro engine, whose names reach the real functions.
                let macro_form = match *w {
                    "define-syntax" => {
                        depth == 1
                            && k > 0
                            && tokens[k - 1] == Token::Open
                            && matches!(
                                tokens.get(k + 1..k + 4),
                                Some([Token::Word(_), Token::Open, Token::Word("syntax-rules")])
                            )
                    }
                    "syntax-rules" => {
                        depth == 2
                            && k >= 4
                            && matches!(
                                &tokens[k - 4..k],
                                [Token::Open, Token::Word("define-syntax"), Token::Word(_), Token::Open]
                            )
                    }
                    _ => true,
                };
                if !macro_form {
                    return Err(format!(
                        "`{w}`: a sandboxed session defines macros only as (define-syntax name (syntax-rules ...)) at the top level, never from inside another form or macro"
                    ));
                }
            }
            Token::Literal => {}
        }
    }
    Ok(())
}

/// Checks a datum `eval` is given in a sandboxed session by the rules of [`check_source`]:
/// its symbols, and how deep it nests.
pub(super) fn check_datum(v: &SteelVal, refused: &[String]) -> Result<(), String> {
    fn walk(v: &SteelVal, depth: usize, refused: &[String]) -> Result<(), String> {
        if depth > MAX_DEPTH {
            return Err(format!(
                "the form nests deeper than {MAX_DEPTH}; a sandboxed session evaluates no deeper"
            ));
        }
        match v {
            SteelVal::SymbolV(s) => {
                let s = s.as_str();
                if let Some(why) = refused_word(s) {
                    return Err(why);
                }
                if s == "define-syntax" {
                    return Err("eval in a sandboxed session defines no macros".to_string());
                }
                if refused.iter().any(|r| r == s) {
                    return Err(format!(
                        "{s} is not available in a sandboxed session: it reaches the machine (files, processes, the environment) or the engine itself"
                    ));
                }
                Ok(())
            }
            SteelVal::ListV(items) => items.iter().try_for_each(|x| walk(x, depth + 1, refused)),
            SteelVal::VectorV(items) => items.iter().try_for_each(|x| walk(x, depth + 1, refused)),
            SteelVal::Pair(p) => {
                walk(p.car_ref(), depth + 1, refused)?;
                walk(p.cdr_ref(), depth + 1, refused)
            }
            SteelVal::SyntaxObject(_) => {
                Err("eval in a sandboxed session takes data, not syntax objects".to_string())
            }
            _ => Ok(()),
        }
    }
    walk(v, 0, refused)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_plan_text_passes() {
        let text = r##"
            ; a comment with defmacro in it
            #| a block comment with #%prim.load |#
            (define (f x) (if (> x 0) #t #f))
            (define-syntax twice (syntax-rules () ((_ e) (begin e e))))
            (displayln "#%prim.spawn-process in a string" #\( #\a '(a b) #(1 2) #:key)
        "##;
        assert_eq!(check_source(text), Ok(()));
    }

    #[test]
    fn reserved_names_and_compile_time_code_are_refused() {
        for (text, part) in [
            // A datum comment hides only its datum from Steel, not the rest of the line.
            ("#;(x) (defmacro (m x) x)", "defmacro"),
            ("(|#%prim.load| 1)", "#%prim.load"),
            ("(#%prim.spawn-process 1)", "#%prim.spawn-process"),
            ("(defmacro (m x) x)", "defmacro"),
            ("(begin-for-syntax (displayln 1))", "begin-for-syntax"),
            ("(define-syntax (m stx) stx)", "syntax-rules"),
            // Macros that define macros: Steel expands those with the real functions.
            (
                "(define-syntax outer (syntax-rules () ((_) (define-syntax inner (syntax-rules () ((_) (env-var 1))))))) (outer)",
                "never from inside another form or macro",
            ),
            (
                "(define-syntax m (syntax-rules () ((_ a b c) (a b c)))) (m define-syntax inner (syntax-rules () ((_) 1)))",
                "never from inside another form or macro",
            ),
            ("(let () (define-syntax m (syntax-rules () ((_) 1))) (m))", "never from inside"),
            ("(require-builtin steel/process)", "require-builtin"),
            ("(##mm123__%#__load 1)", "##mm123"),
            ("#'x", "#'x"),
            ("(display \"open", "not closed"),
        ] {
            let e = check_source(text).unwrap_err();
            assert!(e.contains(part), "{text}: {e}");
        }
    }

    #[test]
    fn nesting_and_size_are_bounded() {
        let deep = format!(
            "{}1{}",
            "(".repeat(MAX_DEPTH + 1),
            ")".repeat(MAX_DEPTH + 1)
        );
        assert!(check_source(&deep).unwrap_err().contains("deeper"));
        let ok = format!("{}1{}", "(".repeat(MAX_DEPTH), ")".repeat(MAX_DEPTH));
        assert_eq!(check_source(&ok), Ok(()));
        let big = " ".repeat(MAX_SOURCE_BYTES + 1);
        assert!(check_source(&big).unwrap_err().contains("bytes"));
    }

    #[test]
    fn reading_is_held_to_the_allowed_directories() {
        let dir = std::env::temp_dir().join("spatula-sandbox-test");
        std::fs::create_dir_all(dir.join("inside")).unwrap();
        std::fs::write(dir.join("inside/a.urdf"), "x").unwrap();
        std::fs::write(dir.join("b.urdf"), "x").unwrap();
        let s = Sandbox::new().allow_reading(dir.join("inside")).unwrap();
        assert!(s.check_read("f", &dir.join("inside/a.urdf")).is_ok());
        let e = s.check_read("f", &dir.join("b.urdf")).unwrap_err();
        assert!(
            e.contains("outside what this sandboxed session may read"),
            "{e}"
        );
        // `..` does not lead out.
        assert!(s.check_read("f", &dir.join("inside/../b.urdf")).is_err());
        assert!(Sandbox::new()
            .allow_reading(dir.join("missing"))
            .unwrap_err()
            .contains("not a directory"));
        assert!(Sandbox::new()
            .check_read("f", &dir.join("inside/a.urdf"))
            .unwrap_err()
            .contains("it may read no files"));
    }
}
