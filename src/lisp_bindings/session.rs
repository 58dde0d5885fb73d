//! A Scheme session: one Steel engine with spatula's vocabulary, evaluating source text.
//!
//! The CLI's `repl`, `run` and `test` are thin layers over this type, and embedders use it
//! the same way:
//!
//! ```no_run
//! let mut s = spatula::Session::new().unwrap();
//! let v = s.eval("(stable? (kitchen-world) 'cup-1)").unwrap();
//! assert_eq!(v.last().unwrap().to_string(), "#t");
//! ```
//!
//! Every evaluation runs under `catch_unwind`: a panic in Rust or inside Steel becomes an
//! [`EvalError`] and the session stays usable. A failed evaluation changes no world (worlds
//! are immutable values); definitions made before the error stay, as in any REPL.
//!
//! Limits (`limits.rs`): [`Session::set_time_limit`] and [`Session::set_memory_limit`]
//! bound each evaluation, `(with-timeout seconds expr)` a part of one, and an
//! [`Interrupter`] (Ctrl-C) stops one; a designator's search in Rust checks them between
//! rounds of candidates, and a watchdog thread interrupts code that never checks. A
//! sandboxed session ([`Session::sandboxed`]) has bounds of its own.

use std::panic::AssertUnwindSafe;

use crate::panics::catch as catch_unwind;
use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};
use std::time::Duration;

use steel::rerrs::SteelErr;
use steel::rvals::SteelVal;
use steel::steel_vm::engine::Engine;
use steel::steel_vm::ThreadStateController;

use super::convert::{custom, pose};
use super::error::{EvalError, EvalErrorKind};
use super::forms::{placed_in_file, SourceFile};
use super::limits::{self, spawn_watchdog, Interrupter, Limits};
use super::print::write_value;
use super::sandbox::Sandbox;
use super::state::{enter, SessionState, Shared, UnhandledFailure};
use super::{builtin_modules, PRELUDE, SCHEME_LIBRARIES};
use crate::designators::RecordedCostmap;
use crate::world::{Pose, World};

/// A value an evaluation returned.
#[derive(Clone, Debug)]
pub struct Value(SteelVal);

impl Value {
    /// True for the unspecified value (what `define` returns); the REPL prints nothing.
    pub fn is_void(&self) -> bool {
        matches!(self.0, SteelVal::Void)
    }

    /// The value as a world, if it is one.
    pub fn as_world(&self) -> Option<World> {
        custom::<World>(&self.0)
    }

    /// The value as a pose, if it is a well-formed `((x y z) (qx qy qz qw))`.
    pub fn as_pose(&self) -> Option<Pose> {
        pose("value", "value", &self.0).ok()
    }

    /// The value as a boolean, if it is `#t` or `#f`.
    pub fn as_bool(&self) -> Option<bool> {
        match self.0 {
            SteelVal::BoolV(b) => Some(b),
            _ => None,
        }
    }

    /// The value as a number.
    pub fn as_f64(&self) -> Option<f64> {
        match self.0 {
            SteelVal::NumV(x) => Some(x),
            SteelVal::IntV(i) => Some(i as f64),
            _ => None,
        }
    }

    /// The elements, if the value is a proper list.
    pub fn as_list(&self) -> Option<Vec<Value>> {
        match &self.0 {
            SteelVal::ListV(l) => Some(l.iter().cloned().map(Value).collect()),
            _ => None,
        }
    }

    /// The symbol's name or the string's text.
    pub fn as_str(&self) -> Option<String> {
        match &self.0 {
            SteelVal::SymbolV(s) | SteelVal::StringV(s) => Some(s.to_string()),
            _ => None,
        }
    }
}

impl Value {
    /// The value as the REPL prints it: `write` syntax with floats rounded to four
    /// decimals (`(1.2 0.5 0.9)`); [`Display`](std::fmt::Display) prints them exactly.
    pub fn readable(&self) -> String {
        super::print::write_readable(&self.0, 4)
    }
}

impl std::fmt::Display for Value {
    /// Scheme `write` syntax: `#t`, `(1.0 2.0)`, `"text"`, `#<world 3 objects: ...>`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&write_value(&self.0))
    }
}

/// The vocabulary and libraries compiled once, from which sessions are made in
/// milliseconds: each is a clone of its engine (Steel's `Engine::clone`: the definitions
/// its programs make are its own) with its own state, seed and watchdog, and its own boxes
/// for what the libraries keep between calls (the trace, the failure handlers, the
/// designator parameters), which a clone would otherwise share. An engine is not `Send`:
/// a template serves the thread that made it.
///
/// The clones share Steel's compiler, which decides where each global name lives: a name
/// defined in one session and then again in another session alive beside it refers, in
/// the first, to the second's binding (the first then reports it a free identifier).
/// Sessions used one after another, as `spatula project` uses them on each thread, are
/// unaffected; sessions alive together that define the same names are each made with
/// [`Session::new`].
///
/// ```no_run
/// let t = spatula::SessionTemplate::new().unwrap();
/// for seed in 0..3 {
///     let mut s = t.session(seed).unwrap();
///     s.eval("(define w (kitchen-world))").unwrap();
/// }
/// ```
pub struct SessionTemplate {
    pub(super) engine: Engine,
    pub(super) sandbox: Option<Arc<Sandbox>>,
}

impl SessionTemplate {
    /// Compiles the vocabulary and the libraries (what [`Session::with_seed`] does for one
    /// session).
    pub fn new() -> Result<SessionTemplate, EvalError> {
        SessionTemplate::build(None)
    }

    /// A template of sandboxed sessions ([`Session::sandboxed`]): each reads only what
    /// `sandbox` allows.
    pub fn sandboxed(sandbox: Sandbox) -> Result<SessionTemplate, EvalError> {
        SessionTemplate::build(Some(Arc::new(sandbox)))
    }

    fn build(sandbox: Option<Arc<Sandbox>>) -> Result<SessionTemplate, EvalError> {
        steel_home();
        let fresh = || match sandbox {
            Some(_) => super::sandbox::engine(),
            None => Engine::new(),
        };
        let mut engine = catch_unwind(AssertUnwindSafe(fresh)).map_err(|p| panic_error(&p))?;
        for m in builtin_modules() {
            engine.register_module(m);
        }
        for (module, _, source) in SCHEME_LIBRARIES {
            engine.register_steel_module(module.to_string(), source.to_string());
        }
        let mut session = Session::around(engine, 0, sandbox.clone());
        session.run_source(PRELUDE, None)?;
        if sandbox.is_some() {
            // Once the libraries are compiled against the real functions: `eval` checks
            // its datum, and what reaches the machine refuses.
            session.run_source(super::sandbox::PRELUDE, None)?;
            super::sandbox::refuse_globals(&mut session.engine);
        }
        Ok(SessionTemplate {
            engine: session.engine,
            sandbox,
        })
    }

    /// A new session whose samplers draw from `seed`, as [`Session::with_seed`] makes one.
    pub fn session(&self, seed: u64) -> Result<Session, EvalError> {
        Session::cloned(&self.engine, seed, self.sandbox.clone())
    }
}

/// A Scheme session. See the module docs.
pub struct Session {
    pub(super) engine: Engine,
    pub(super) state: Shared,
    controller: ThreadStateController,
    limits: Limits,
}

fn steel_home() {
    static ONCE: OnceLock<()> = OnceLock::new();
    ONCE.get_or_init(|| {
        // Without STEEL_HOME every engine prints "Unable to create steel home directory".
        if std::env::var_os("STEEL_HOME").is_none() {
            let dir = std::env::temp_dir().join("spatula-steel-home");
            let _ = std::fs::create_dir_all(&dir);
            std::env::set_var("STEEL_HOME", dir);
        }
    });
}

impl Session {
    /// A session with seed 0.
    pub fn new() -> Result<Session, EvalError> {
        Session::with_seed(0)
    }

    /// A session whose samplers draw from `seed`: the same seed and the same program give
    /// the same answers. It compiles the vocabulary and libraries (about a second of CPU);
    /// a program making many sessions makes them from a [`SessionTemplate`] instead.
    pub fn with_seed(seed: u64) -> Result<Session, EvalError> {
        let template = SessionTemplate::new()?;
        Ok(Session::around(template.engine, seed, None))
    }

    /// A session for plan text you did not write: the whole vocabulary, none of the
    /// machine. It reads no files (the built-in robots and kitchen need none) and writes
    /// none; Steel's processes, environment variables, network, nested engines and
    /// `require` of files are refused, and so is text that would run code while it is
    /// compiled (see the `sandbox` module). Errors, `help` and the time limit work as in
    /// any session.
    ///
    /// ```no_run
    /// let mut s = spatula::Session::sandboxed().unwrap();
    /// assert!(s.eval("(stable? (kitchen-world) 'cup-1)").is_ok());
    /// let e = s.eval(r#"(open-input-file "/etc/passwd")"#).unwrap_err();
    /// assert!(e.message.contains("sandbox"));
    /// ```
    pub fn sandboxed() -> Result<Session, EvalError> {
        Session::sandboxed_with(Sandbox::new())
    }

    /// A sandboxed session that may read the URDFs and meshes `sandbox` allows.
    pub fn sandboxed_with(sandbox: Sandbox) -> Result<Session, EvalError> {
        let template = SessionTemplate::sandboxed(sandbox)?;
        Ok(Session::around(template.engine, 0, template.sandbox))
    }

    /// Whether this session is sandboxed, and what it may read.
    pub fn sandbox(&self) -> Option<Arc<Sandbox>> {
        self.state.lock().sandbox.clone()
    }

    /// A session over a clone of `engine` (a template's), with its own state and its own
    /// library boxes.
    pub(super) fn cloned(
        engine: &Engine,
        seed: u64,
        sandbox: Option<Arc<Sandbox>>,
    ) -> Result<Session, EvalError> {
        let engine =
            catch_unwind(AssertUnwindSafe(|| engine.clone())).map_err(|p| panic_error(&p))?;
        let mut session = Session::around(engine, seed, sandbox);
        session.run_source(
            "(%fresh-designator-state!) (%fresh-failure-state!) (%fresh-plan-state!)",
            None,
        )?;
        Ok(session)
    }

    /// A session over `engine`, its state new, with its watchdog.
    fn around(engine: Engine, seed: u64, sandbox: Option<Arc<Sandbox>>) -> Session {
        let mut fresh = SessionState::new(seed);
        // A sandbox's bounds; its memory limit where allocations are counted.
        let limits = match &sandbox {
            Some(s) => Limits {
                time: s.time_limit(),
                memory: s.memory_limit().filter(|_| crate::memory::installed()),
            },
            None => Limits::default(),
        };
        fresh.sandbox = sandbox;
        let state = Shared::new(fresh);
        let controller = engine.get_thread_state_controller();
        spawn_watchdog(state.downgrade(), controller.clone());
        Session {
            engine,
            state,
            controller,
            limits,
        }
    }

    /// Evaluates `source` (any number of expressions) and returns their values.
    pub fn eval(&mut self, source: &str) -> Result<Vec<Value>, EvalError> {
        self.admit(source)?;
        self.run_source(source, None)
    }

    /// In a sandboxed session, refuses text that may not be compiled there
    /// ([`super::sandbox::check_source`]), changing nothing.
    pub(super) fn admit(&self, source: &str) -> Result<(), EvalError> {
        if self.state.lock().sandbox.is_none() {
            return Ok(());
        }
        super::sandbox::check_source(source).map_err(|message| EvalError {
            kind: EvalErrorKind::Scheme,
            report: message.clone(),
            message,
            location: None,
        })
    }

    fn run_source(&mut self, source: &str, path: Option<PathBuf>) -> Result<Vec<Value>, EvalError> {
        // Steel reads the file's metadata when given a path, so only real files get one.
        self.run_with(|engine| match path {
            Some(p) => engine.compile_and_run_raw_program_with_path(source.to_string(), p),
            None => engine.compile_and_run_raw_program(source.to_string()),
        })
    }

    /// Runs `f` on the engine as an evaluation: this session's state current, its limits
    /// and interruptions in force, panics caught, errors reported.
    pub(super) fn run_with(
        &mut self,
        f: impl FnOnce(&mut Engine) -> Result<Vec<SteelVal>, SteelErr>,
    ) -> Result<Vec<Value>, EvalError> {
        self.limits.start(&self.state, &self.controller);
        let _current = enter(&self.state);
        let meter = self.state.lock().memory.clone();
        let engine = &mut self.engine;
        let result = {
            let _counted = meter.enter();
            catch_unwind(AssertUnwindSafe(|| f(engine)))
        };
        let stopped = limits::end(&self.state, &self.controller);
        match result {
            Ok(Ok(values)) => Ok(values.into_iter().map(Value).collect()),
            Ok(Err(e)) => Err(limits::stopped_error(self.scheme_error(e), stopped)),
            Err(p) => Err(panic_error(&p)),
        }
    }

    /// Limits every later evaluation (`eval`, `eval_file`, `call`) to `limit` of wall
    /// time (`None`: no limit, the default). Designator searches stop at their next round
    /// with a catchable `timeout:` error; code that never checks is interrupted half a
    /// second later. Either way the evaluation fails with [`EvalErrorKind::TimedOut`] and
    /// the session stays usable.
    pub fn set_time_limit(&mut self, limit: Option<Duration>) {
        self.limits.time = limit;
    }

    /// Limits every later evaluation to holding `bytes` of memory it allocated (`None`: no
    /// limit, the default outside a sandbox): lists, worlds, images, costmaps, Steel's call
    /// frames, whatever the evaluation's thread allocates and has not freed. Past it the
    /// evaluation is interrupted within milliseconds and fails with
    /// [`EvalErrorKind::MemoryLimit`]; what it held is freed and the session stays usable.
    /// Refused, changing nothing, outside 1 MiB to 1 TiB, and when the program does not
    /// count allocations ([`crate::memory::CountingAllocator`] is not its global
    /// allocator).
    pub fn set_memory_limit(&mut self, bytes: Option<u64>) -> Result<(), String> {
        limits::check_memory_limit(bytes)?;
        self.limits.memory = bytes;
        Ok(())
    }

    /// The memory limit of its evaluations, bytes.
    pub fn memory_limit(&self) -> Option<u64> {
        self.limits.memory
    }

    /// Calls the Scheme function bound to `name` with `args` (values from earlier
    /// evaluations) and returns its value. Cheaper than `eval` for a function called many
    /// times: nothing is compiled.
    pub fn call(&mut self, name: &str, args: &[Value]) -> Result<Value, EvalError> {
        self.limits.start(&self.state, &self.controller);
        let _current = enter(&self.state);
        let meter = self.state.lock().memory.clone();
        let engine = &mut self.engine;
        let args: Vec<SteelVal> = args.iter().map(|v| v.0.clone()).collect();
        let result = {
            let _counted = meter.enter();
            catch_unwind(AssertUnwindSafe(|| {
                engine.call_function_by_name_with_args(name, args)
            }))
        };
        let stopped = limits::end(&self.state, &self.controller);
        match result {
            Ok(Ok(v)) => Ok(Value(v)),
            Ok(Err(e)) => Err(limits::stopped_error(self.scheme_error(e), stopped)),
            Err(p) => Err(panic_error(&p)),
        }
    }

    /// Reads and evaluates a file; errors are located as `path:line:col`.
    pub fn eval_file(&mut self, path: &Path) -> Result<Vec<Value>, EvalError> {
        let file = super::forms::read_file(path)?;
        self.admit(&file.source)?;
        self.run_file(&file, |s| s.run_source(&file.marked, file.steel_path()))
    }

    /// `run` (an evaluation of `file`, compiled here or before) as [`Session::eval_file`]
    /// gives it: the running form followed from the file's first, the markers left out of
    /// its values, its error placed in the file.
    pub(super) fn run_file(
        &mut self,
        file: &SourceFile,
        run: impl FnOnce(&mut Session) -> Result<Vec<Value>, EvalError>,
    ) -> Result<Vec<Value>, EvalError> {
        self.state.lock().user_form = file.first;
        let result = run(self);
        let form = self.state.lock().user_form.take();
        let marked =
            |v: &Value| matches!(&v.0, SteelVal::SymbolV(s) if s.as_str() == super::forms::MARKED);
        result
            .map(|vs| vs.into_iter().filter(|v| !marked(v)).collect())
            .map_err(|e| placed_in_file(e, &file.path, &file.source, form))
    }

    /// A handle that interrupts this session's evaluations from another thread.
    pub fn interrupter(&self) -> Interrupter {
        Interrupter(self.controller.clone(), self.state.lock().stop.clone())
    }

    /// The REPL's belief state, `(current-world)`.
    pub fn current_world(&self) -> World {
        self.state.lock().current_world.clone()
    }

    /// Replaces the belief state.
    pub fn set_current_world(&mut self, world: World) {
        self.state.lock().current_world = world;
    }

    /// Starts (or stops) keeping the costmap of every location designator's search, for
    /// pictures of them (`spatula render`).
    pub fn record_costmaps(&mut self, on: bool) {
        self.state.lock().recorded_costmaps = on.then(Default::default);
    }

    /// Print notices (see [`Session::take_notices`]) on standard error as they arise, as the
    /// REPL and `spatula run` do, instead of keeping them.
    pub fn print_notices(&mut self, on: bool) {
        self.state.lock().notices_to_stderr = on;
    }

    /// What the session has to tell its user and has not yet told: the warnings of each
    /// URDF file `assert-urdf` loaded, the first time it loaded it (a line naming the file,
    /// then one line per warning). The REPL and `spatula run` print these after every
    /// evaluation; an embedding program may show or ignore them.
    pub fn take_notices(&mut self) -> Vec<String> {
        std::mem::take(&mut self.state.lock().notices)
    }

    /// The costmaps kept since [`record_costmaps`](Self::record_costmaps), in order, each
    /// with the solutions its designator has found by now; recording goes on.
    pub fn recorded_costmaps(&self) -> Vec<RecordedCostmap> {
        self.state
            .lock()
            .recorded_costmaps
            .as_ref()
            .map(|r| r.read())
            .unwrap_or_default()
    }

    /// From now on, designator searches report how far they got here (what a progress
    /// bar polls from another thread).
    pub fn search_progress(&mut self) -> Arc<std::sync::Mutex<crate::designators::SearchProgress>> {
        let mut s = self.state.lock();
        s.progress.get_or_insert_with(Default::default).clone()
    }

    /// The session seed.
    pub fn seed(&self) -> u64 {
        self.state.lock().seed
    }

    /// Sets the seed of the world `(vary ...)` makes: `Some(k)` varies the belief state as
    /// world `k` of a projection has it; `None` (the default) leaves it as written.
    pub fn set_world_seed(&mut self, seed: Option<u64>) {
        self.state.lock().world_seed = seed;
    }

    /// The failure a `top-level` plan last ended with, unhandled (or the invalid world a
    /// `vary` made), taken.
    pub fn take_unhandled_failure(&mut self) -> Option<UnhandledFailure> {
        self.state.lock().unhandled.take()
    }

    /// What `(vary ...)` drew in this session, and the world it was given (the belief
    /// state as written), taken.
    pub fn take_varied(&mut self) -> (crate::projection::variation::Varied, Option<World>) {
        let mut s = self.state.lock();
        (std::mem::take(&mut s.varied), s.varied_from.take())
    }

    /// How many designator candidates this session's searches have drawn.
    pub fn candidates_tried(&self) -> u64 {
        self.state.lock().candidates_tried
    }

    /// Drops what programs print (`display`, plan traces) instead of writing it to standard
    /// output.
    pub fn discard_output(&mut self, on: bool) {
        self.state.lock().discard_output = on;
    }

    fn scheme_error(&self, e: SteelErr) -> EvalError {
        let full = e.to_string();
        let kind_prefix = format!("Error: {:?}: ", e.kind());
        let mut message = full
            .strip_prefix(&kind_prefix)
            .unwrap_or(&full)
            .trim()
            .to_string();
        let interrupted = message.contains("Interrupted by user");
        if interrupted {
            message = "interrupted".to_string();
        }
        // Input without a file (REPL lines, `eval`) has no name in Steel's report.
        let mut report = self
            .engine
            .raise_error_to_string(e.clone())
            .unwrap_or_else(|| message.clone())
            .replace("┌─ :", "┌─ <input>:");
        // A sandboxed session's `require` of anything but a module it has.
        if message.starts_with("Unable to find builtin module") && self.sandbox().is_some() {
            let better = format!(
                "{message}: a sandboxed session requires only Steel's and spatula's own modules, never a file"
            );
            report = report.replace(&message, &better);
            message = better;
        }
        // Steel's arity errors for Scheme functions say "function expected 2 arguments,
        // found 1"; the report underlines the call, so the message can name it.
        if let Some(rest) = message.strip_prefix("function expected ") {
            if let Some(f) = name_under_caret(&report) {
                let better = format!("{f}: expected {}", rest.replacen("found", "got", 1));
                report = report.replace(&message, &better);
                message = better;
            }
        }
        // Steel 0.8.3 stops a program at STEEL_STACK_LIMIT nested calls with "stack
        // overflowed!" and the call underlined: say which function and what to do.
        if message == "stack overflowed!" {
            let f = call_under_caret(&report).unwrap_or_else(|| "a function".to_string());
            let better = format!(
                "stack depth exceeded in `{f}`: more than {STEEL_STACK_LIMIT} nested calls; a \
                 function that calls itself without end? Give it a case that returns, or make \
                 the call the last thing it does (a tail call runs in constant space)"
            );
            report = report.replace(&message, &better);
            message = better;
        }
        // The report lists the failing call and the calls around it; the user's code is the
        // first place that is not inside spatula's own Scheme libraries.
        let places: Vec<String> = report
            .lines()
            .filter_map(|l| l.split_once("┌─ ").map(|(_, loc)| loc.trim().to_string()))
            .collect();
        // A place inside the libraries is none of the user's: no location then.
        let location = places
            .iter()
            .find(|p| !p.starts_with("spatula/") && !p.starts_with("#%private"))
            .cloned();
        EvalError {
            kind: if interrupted {
                EvalErrorKind::Interrupted
            } else {
                EvalErrorKind::Scheme
            },
            message,
            location,
            report,
        }
    }
}

/// Steel 0.8.3's `STACK_LIMIT` (vm.rs): the nested calls after which it stops a program.
const STEEL_STACK_LIMIT: &str = "10,000,000";

/// The function called by the call a Steel report points at (its caret under the call's
/// opening parenthesis): `f` for `(f (+ n 1))`.
fn call_under_caret(report: &str) -> Option<String> {
    let lines: Vec<&str> = report.lines().collect();
    lines.windows(2).find_map(|w| {
        let (source, carets) = (w[0], w[1]);
        let start = carets.find('^')?;
        let rest: String = source
            .chars()
            .skip(carets[..start].chars().count())
            .collect();
        let name: String = rest
            .trim_start_matches('(')
            .chars()
            .take_while(|c| !c.is_whitespace() && *c != '(' && *c != ')')
            .collect();
        (!name.is_empty()).then_some(name)
    })
}

/// The text a Steel report underlines with `^^^` in the source line above the carets.
fn name_under_caret(report: &str) -> Option<String> {
    let lines: Vec<&str> = report.lines().collect();
    lines.windows(2).find_map(|w| {
        let (source, carets) = (w[0], w[1]);
        let start = carets.find('^')?;
        let len = carets[start..].chars().take_while(|&c| c == '^').count();
        // The two lines share their prefix (line number gutter and `│ `) up to the carets.
        let text: String = source
            .chars()
            .skip(carets[..start].chars().count())
            .take(len)
            .collect();
        let name = text.trim_start_matches('(').trim();
        (!name.is_empty() && !name.contains(char::is_whitespace)).then(|| name.to_string())
    })
}

fn panic_error(p: &Box<dyn std::any::Any + Send>) -> EvalError {
    let what = p
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string());
    let message = format!("internal error (caught; the session is still usable): {what}");
    EvalError {
        kind: EvalErrorKind::Panic,
        message: message.clone(),
        location: None,
        report: message,
    }
}
