//! Scheme module `spatula/base`: helpers the Scheme libraries build on.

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
    scheme_fn!(m, "value->string", "value", |a| {
        Ok(SteelVal::StringV(write_value(&a[0]).into()))
    });
    scheme_fn!(m, "display->string", "value", |a| {
        Ok(SteelVal::StringV(display_value(&a[0]).into()))
    });
    m
}
