//! Scheme module `spatula/base`: helpers the Scheme libraries build on.

use std::io::Write;

use steel::rvals::SteelVal;
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{add_functions, error, number, string, Native, SResult};
use super::print::{display_value, write_value};
use super::state::{current_state, Deadline, DeadlineKind};

/// The `spatula/base` module.
pub fn module() -> BuiltInModule {
    let mut m = BuiltInModule::new("spatula/base");
    add_functions(&mut m, FUNCTIONS);
    m
}

/// The module's functions: Scheme name, parameters, the Rust function.
const FUNCTIONS: &[Native] = &[
    native!("raise-error", "message", raise_error),
    native!("temp-directory", "", temp_directory),
    native!("%sandboxed?", "", sandboxed),
    native!("%sandbox-check-size", "name arguments", sandbox_check_size),
    native!("%sandbox-check-datum", "form", sandbox_check_datum),
    native!(
        "%sandbox-check-depth",
        "name arguments",
        sandbox_check_depth
    ),
    native!("%push-deadline!", "seconds", push_deadline),
    native!("%pop-deadline!", "", pop_deadline),
    native!("check-time", "", check_time),
    native!("%at-form!", "line column", at_form),
    native!("value->string", "value", value_to_string),
    native!("display->string", "value", display_to_string),
    native!("display", "value", display),
    native!("write", "value", write),
    native!("newline", "", newline),
    native!("displayln", ". values", displayln),
];

/// Steel's own `error` prefixes its message with a space and prints irritants its own
/// way; spatula's libraries raise through this for clean messages.
fn raise_error(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Err(error(string(fname, "the message", &a[0])?))
}

/// `(%sandboxed?)`: whether the session is sandboxed (the libraries refuse what writes).
fn sandboxed(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::BoolV(current_state().lock().sandbox.is_some()))
}

/// `(%sandbox-check-size name args)`: in a sandboxed session, refuses a constructor call
/// that would allocate more than the evaluation's memory limit at once (1 GiB without one).
fn sandbox_check_size(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let name = super::convert::name(fname, "the function", &a[0])?;
    let args = super::convert::list(fname, "the arguments", &a[1])?;
    let budget = {
        let s = current_state();
        let s = s.lock();
        match s.sandbox {
            None => return Ok(SteelVal::Void),
            Some(_) => s.memory_limit.unwrap_or(1 << 30),
        }
    };
    super::sandbox::check_size(&name, &args, budget).map_err(error)?;
    Ok(SteelVal::Void)
}

/// `(%sandbox-check-datum form)`: what a sandboxed session's `eval` checks first.
fn sandbox_check_datum(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    super::sandbox::check_datum(&a[0], super::sandbox::refused_names())
        .map_err(|m| error(format!("eval: {m}")))?;
    Ok(SteelVal::Void)
}

/// `(%sandbox-check-depth name args)`: what a sandboxed session's hashing functions check
/// first.
fn sandbox_check_depth(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let name = super::convert::name(fname, "the function", &a[0])?;
    let args = super::convert::list(fname, "the arguments", &a[1])?;
    super::sandbox::check_depth(&name, &args).map_err(error)?;
    Ok(SteelVal::Void)
}

fn temp_directory(fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    use steel::rvals::IntoSteelVal;
    // It comes from $TMPDIR, and a sandboxed session writes no files there anyway.
    super::convert::writable(fname)?;
    std::env::temp_dir()
        .to_string_lossy()
        .trim_end_matches('/')
        .to_string()
        .into_steelval()
}

/// Limits (lib/designators.scm's `with-timeout`): deadlines nest, innermost last.
fn push_deadline(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    const F: &str = "with-timeout";
    let secs = number(F, "the limit (seconds)", &a[0])?;
    if !(secs.is_finite() && secs > 0.0 && secs <= 1e6) {
        return Err(error(format!(
            "{F}: the limit must be a positive number of seconds (at most 1e6), got {}",
            super::convert::show(&a[0])
        )));
    }
    current_state().lock().deadlines.push(Deadline {
        at: std::time::Instant::now() + std::time::Duration::from_secs_f64(secs),
        seconds: secs,
        what: DeadlineKind::WithTimeout,
    });
    Ok(SteelVal::Void)
}

fn pop_deadline(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    let shared = current_state();
    let mut s = shared.lock();
    if let Some(k) = s
        .deadlines
        .iter()
        .rposition(|d| d.what == DeadlineKind::WithTimeout)
    {
        s.deadlines.remove(k);
    }
    Ok(SteelVal::Void)
}

/// Marks the user's top-level form about to run (see `forms`); its value, the symbol
/// `forms::MARKED`, is left out of the file's values.
fn at_form(fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let line = number(fname, "the line", &a[0])? as usize;
    let column = number(fname, "the column", &a[1])? as usize;
    current_state().lock().user_form = Some((line, column));
    Ok(SteelVal::SymbolV(super::forms::MARKED.into()))
}

fn check_time(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    match current_state().lock().overdue() {
        Some(why) => Err(error(why)),
        None => Ok(SteelVal::Void),
    }
}

fn value_to_string(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::StringV(write_value(&a[0]).into()))
}

fn display_to_string(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    Ok(SteelVal::StringV(display_value(&a[0]).into()))
}

/// Printing with Scheme's spelling (#t, #f) and spatula's values (#<world ...>).
/// `display` and `write` take one value (R7RS, without ports); `displayln` takes any
/// number of values and prints them without separators, then a newline.
fn display(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    print_to(a, false, "")
}

fn write(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    print_to(a, true, "")
}

fn newline(_fname: &str, _a: &[SteelVal]) -> SResult<SteelVal> {
    print_to(&[], false, "\n")
}

fn displayln(_fname: &str, a: &[SteelVal]) -> SResult<SteelVal> {
    let mut out = String::new();
    for v in a {
        out.push_str(&display_value(v));
    }
    out.push('\n');
    print_text(&out)
}

pub(super) fn print_text(text: &str) -> super::convert::SResult<SteelVal> {
    if super::state::current_state().lock().discard_output {
        return Ok(SteelVal::Void);
    }
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes());
    let _ = out.flush();
    Ok(SteelVal::Void)
}

fn print_to(a: &[SteelVal], quoted: bool, end: &str) -> super::convert::SResult<SteelVal> {
    let text = match a.first() {
        Some(v) if quoted => write_value(v),
        Some(v) => display_value(v),
        None => String::new(),
    };
    print_text(&format!("{text}{end}"))
}
