//! Scheme module `spatula/base`: helpers the Scheme libraries build on.

use std::io::Write;

use steel::rvals::SteelVal;
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{error, number, string};
use super::print::{display_value, write_value};
use super::state::{current_state, Deadline, DeadlineKind};

/// The `spatula/base` module.
pub fn module() -> BuiltInModule {
    let mut m = BuiltInModule::new("spatula/base");
    // Steel's own `error` prefixes its message with a space and prints irritants its own
    // way; spatula's libraries raise through this for clean messages.
    scheme_fn!(m, "raise-error", "message", |a| {
        Err(error(string("raise-error", "the message", &a[0])?))
    });
    scheme_fn!(m, "temp-directory", "", |_a| {
        use steel::rvals::IntoSteelVal;
        std::env::temp_dir()
            .to_string_lossy()
            .trim_end_matches('/')
            .to_string()
            .into_steelval()
    });
    // Limits (lib/designators.scm's `with-timeout`): deadlines nest, innermost last.
    scheme_fn!(m, "%push-deadline!", "seconds", |a| {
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
    });
    scheme_fn!(m, "%pop-deadline!", "", |_a| {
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
    });
    scheme_fn!(m, "check-time", "", |_a| {
        match current_state().lock().overdue() {
            Some(why) => Err(error(why)),
            None => Ok(SteelVal::Void),
        }
    });
    scheme_fn!(m, "value->string", "value", |a| {
        Ok(SteelVal::StringV(write_value(&a[0]).into()))
    });
    scheme_fn!(m, "display->string", "value", |a| {
        Ok(SteelVal::StringV(display_value(&a[0]).into()))
    });
    // Printing with Scheme's spelling (#t, #f) and spatula's values (#<world ...>).
    // `display` and `write` take one value (R7RS, without ports); `displayln` takes any
    // number of values and prints them without separators, then a newline.
    scheme_fn!(m, "display", "value", |a| print_to(a, false, ""));
    scheme_fn!(m, "write", "value", |a| print_to(a, true, ""));
    scheme_fn!(m, "newline", "", |_a| print_to(&[], false, "\n"));
    scheme_fn!(m, "displayln", ". values", |a| {
        let mut out = String::new();
        for v in a {
            out.push_str(&display_value(v));
        }
        out.push('\n');
        print_text(&out)
    });
    m
}

pub(super) fn print_text(text: &str) -> super::convert::SResult<SteelVal> {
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
