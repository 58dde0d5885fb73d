//! Scheme module `spatula/base`: helpers the Scheme libraries build on.

use std::io::Write;

use steel::rvals::SteelVal;
use steel::steel_vm::builtin::BuiltInModule;

use super::convert::{error, string};
use super::print::{display_value, write_value};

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

fn print_text(text: &str) -> super::convert::SResult<SteelVal> {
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
