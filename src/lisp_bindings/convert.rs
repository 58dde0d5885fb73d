//! Conversions between Scheme values and spatula's Rust types, with errors that name the
//! function, the argument, the bad value and what would be accepted.

use crate::robot::Datum;
use steel::gc::ShareableMut;
use steel::rerrs::{ErrorKind, SteelErr};
use steel::rvals::{Custom, IntoSteelVal, SteelVal};
use steel::steel_vm::builtin::{Arity, BuiltInModule};

use super::print::write_value;
use crate::world::{Pose, World};

/// Result of a Scheme-visible Rust function.
pub type SResult<T> = Result<T, SteelErr>;

/// A Scheme error carrying `message` (no quotes, no prefix).
pub fn error(message: impl Into<String>) -> SteelErr {
    SteelErr::new(ErrorKind::Generic, message.into())
}

/// Maps any displayable error into a Scheme error prefixed with the function name.
pub fn fail<E: std::fmt::Display>(fname: &str) -> impl Fn(E) -> SteelErr + '_ {
    move |e| error(format!("{fname}: {e}"))
}

/// Refuses, in a sandboxed session, a function that writes files.
pub fn writable(fname: &str) -> SResult<()> {
    match super::state::current_state().lock().sandbox {
        Some(_) => Err(error(super::sandbox::no_writes(fname))),
        None => Ok(()),
    }
}

/// `path`, when the session may read it: any path in an ordinary session, one under the
/// allowed directories in a sandboxed one.
pub fn readable(fname: &str, path: &std::path::Path) -> SResult<std::path::PathBuf> {
    let sandbox = super::state::current_state().lock().sandbox.clone();
    match sandbox {
        Some(s) => s.check_read(fname, path).map_err(error),
        None => Ok(path.to_path_buf()),
    }
}

/// [`fail`] for a robot model's own errors in a call about the world's robot `robot`: they
/// name the robot object (`pr2`), not the model's URDF name (`spatula-pr2`).
pub fn fail_robot<'a>(
    fname: &'a str,
    robot: &'a str,
) -> impl Fn(crate::robot::RobotError) -> SteelErr + 'a {
    move |e| error(format!("{fname}: {}", e.about(robot)))
}

/// Checks a call's argument count against `params`, a signature such as
/// `"world object"` (one word per argument; `[x]` marks an optional one, and a trailing
/// `. rest` allows any number more). The error shows the signature.
pub fn check_arity(args: &[SteelVal], name: &str, params: &str) -> SResult<()> {
    let (min, max) = arity_of(params);
    if args.len() >= min && max.is_none_or(|m| args.len() <= m) {
        return Ok(());
    }
    let expected = match max {
        Some(m) if m == min => format!("{min}"),
        Some(m) => format!("{min} to {m}"),
        None => format!("at least {min}"),
    };
    Err(SteelErr::new(
        ErrorKind::ArityMismatch,
        format!(
            "({name}{}{params}) takes {expected} argument{}, got {}",
            if params.is_empty() { "" } else { " " },
            if min == 1 && max.is_none_or(|m| m == 1) {
                ""
            } else {
                "s"
            },
            args.len()
        ),
    ))
}

/// One Scheme-visible Rust function of a binding module (rows are written with `native!`).
pub struct Native {
    /// The Scheme name.
    pub name: &'static str,
    /// The parameters, as [`check_arity`] reads them.
    pub params: &'static str,
    /// The function, arity checked.
    pub call: fn(&[SteelVal]) -> SResult<SteelVal>,
}

/// Registers a module's table of functions (and their signatures, for `help` and the
/// bad-input tables).
pub fn add_functions(module: &mut BuiltInModule, functions: &[Native]) {
    for f in functions {
        super::signatures::record(module.name().as_ref(), f.name, f.params);
        module.register_native_fn(f.name, f.call, Arity::AtLeast(0));
    }
}

fn arity_of(params: &str) -> (usize, Option<usize>) {
    let mut min = 0;
    let mut max = 0;
    let mut rest = false;
    for w in params.split_whitespace() {
        if w == "." {
            rest = true;
            break;
        }
        if w.starts_with('[') {
            max += 1;
        } else {
            min += 1;
            max += 1;
        }
    }
    (min, if rest { None } else { Some(max) })
}

/// How a value prints in an error message: Scheme syntax, cut to 80 characters.
pub fn show(v: &SteelVal) -> String {
    let s = write_value(v);
    if s.chars().count() > 80 {
        let cut: String = s.chars().take(77).collect();
        format!("{cut}...")
    } else {
        s
    }
}

fn bad(fname: &str, what: &str, expected: &str, v: &SteelVal) -> SteelErr {
    error(format!(
        "{fname}: {what} must be {expected}, got {}",
        show(v)
    ))
}

/// A number (integer, rational or float) as `f64`. NaN and infinities are accepted here;
/// callers that need finite numbers use [`finite`].
pub fn number(fname: &str, what: &str, v: &SteelVal) -> SResult<f64> {
    match v {
        SteelVal::NumV(x) => Ok(*x),
        SteelVal::IntV(i) => Ok(*i as f64),
        SteelVal::Rational(r) => Ok(*r.numer() as f64 / *r.denom() as f64),
        SteelVal::BigNum(b) => Ok(b.to_string().parse::<f64>().unwrap_or(f64::NAN)),
        _ => Err(bad(fname, what, "a number", v)),
    }
}

/// A finite number as `f64`.
pub fn finite(fname: &str, what: &str, v: &SteelVal) -> SResult<f64> {
    let x = number(fname, what, v)?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(error(format!(
            "{fname}: {what} must be a finite number, got {}",
            show(v)
        )))
    }
}

/// A non-negative integer.
pub fn count(fname: &str, what: &str, v: &SteelVal) -> SResult<u64> {
    match v {
        SteelVal::IntV(i) if *i >= 0 => Ok(*i as u64),
        SteelVal::NumV(x) if x.fract() == 0.0 && *x >= 0.0 && *x < 9.0e15 => Ok(*x as u64),
        _ => Err(bad(fname, what, "a non-negative integer", v)),
    }
}

/// A symbol or string as a name.
pub fn name(fname: &str, what: &str, v: &SteelVal) -> SResult<String> {
    match v {
        SteelVal::SymbolV(s) | SteelVal::StringV(s) => Ok(s.to_string()),
        _ => Err(bad(fname, what, "a symbol such as 'mug", v)),
    }
}

/// A string.
pub fn string(fname: &str, what: &str, v: &SteelVal) -> SResult<String> {
    match v {
        SteelVal::StringV(s) => Ok(s.to_string()),
        _ => Err(bad(fname, what, "a string", v)),
    }
}

/// A boolean (only `#t` and `#f`).
pub fn boolean(fname: &str, what: &str, v: &SteelVal) -> SResult<bool> {
    match v {
        SteelVal::BoolV(b) => Ok(*b),
        _ => Err(bad(fname, what, "#t or #f", v)),
    }
}

/// The elements of a proper list.
pub fn list(fname: &str, what: &str, v: &SteelVal) -> SResult<Vec<SteelVal>> {
    match v {
        SteelVal::ListV(l) => Ok(l.iter().cloned().collect()),
        _ => Err(bad(fname, what, "a list", v)),
    }
}

/// A world value.
pub fn world(fname: &str, v: &SteelVal) -> SResult<World> {
    custom::<World>(v).ok_or_else(|| {
        let hint = if matches!(v, SteelVal::SymbolV(_)) {
            " (a fresh logic variable? this argument must be bound to a world)"
        } else {
            ""
        };
        error(format!(
            "{fname}: the world argument must be a world such as (kitchen-world), got {}{hint}",
            show(v)
        ))
    })
}

/// A value of custom type `T`, if `v` holds one.
pub fn custom<T: Custom + Clone + 'static>(v: &SteelVal) -> Option<T> {
    match v {
        SteelVal::Custom(c) => c.read().as_any_ref().downcast_ref::<T>().cloned(),
        _ => None,
    }
}

const POSE_SHAPE: &str = "a pose ((x y z) (qx qy qz qw)) of finite numbers, e.g. ((1.0 0.5 0.9) (0 0 0 1)) or (make-pose 1.0 0.5 0.9)";

/// A pose `((x y z) (qx qy qz qw))`: finite numbers, non-zero quaternion (normalised).
pub fn pose(fname: &str, what: &str, v: &SteelVal) -> SResult<Pose> {
    let shape_err = || {
        error(format!(
            "{fname}: {what} must be {POSE_SHAPE}; got {}",
            show(v)
        ))
    };
    let parts = match v {
        SteelVal::ListV(l) if l.len() == 2 => l.iter().cloned().collect::<Vec<_>>(),
        _ => return Err(shape_err()),
    };
    let nums = |p: &SteelVal, n: usize| -> SResult<Vec<f64>> {
        match p {
            SteelVal::ListV(l) if l.len() == n => l
                .iter()
                .map(|x| number(fname, what, x).map_err(|_| shape_err()))
                .collect(),
            _ => Err(shape_err()),
        }
    };
    let t = nums(&parts[0], 3)?;
    let q = nums(&parts[1], 4)?;
    Pose::try_new([t[0], t[1], t[2]], [q[0], q[1], q[2], q[3]])
        .map_err(|e| error(format!("{fname}: {what}: {e}; got {}", show(v))))
}

/// A pose as the Scheme list `((x y z) (qx qy qz qw))`.
pub fn pose_value(p: &Pose) -> SteelVal {
    let [x, y, z] = p.xyz();
    let [qx, qy, qz, qw] = p.quaternion();
    make_list(vec![
        make_list(vec![
            SteelVal::NumV(x),
            SteelVal::NumV(y),
            SteelVal::NumV(z),
        ]),
        make_list(vec![
            SteelVal::NumV(qx),
            SteelVal::NumV(qy),
            SteelVal::NumV(qz),
            SteelVal::NumV(qw),
        ]),
    ])
}

/// A proper list.
pub fn make_list(items: Vec<SteelVal>) -> SteelVal {
    items.into_steelval().unwrap_or(SteelVal::Void)
}

/// `(cons a b)`: a list when `b` is one, else a pair.
pub fn cons(a: SteelVal, b: SteelVal) -> SteelVal {
    let (mut a, mut b) = (a, b);
    steel::primitives::lists::cons(&mut a, &mut b).unwrap_or(SteelVal::Void)
}

/// A symbol.
pub fn symbol(s: &str) -> SteelVal {
    SteelVal::SymbolV(s.into())
}

/// A list of symbols.
pub fn symbols<S: AsRef<str>>(names: &[S]) -> SteelVal {
    make_list(names.iter().map(|n| symbol(n.as_ref())).collect())
}

/// Keyword options `'key value ...` after the fixed arguments, as (key, value) pairs; an
/// odd count or a non-symbol key is an error naming the accepted keys.
pub fn options(
    fname: &str,
    rest: &[SteelVal],
    accepted: &[&str],
) -> SResult<Vec<(String, SteelVal)>> {
    let known = accepted
        .iter()
        .map(|k| format!("'{k}"))
        .collect::<Vec<_>>()
        .join(" ");
    if !rest.len().is_multiple_of(2) {
        return Err(error(format!(
            "{fname}: options come in pairs 'key value; {} has no value (accepted keys: {known})",
            show(&rest[rest.len() - 1])
        )));
    }
    let mut out = Vec::new();
    for kv in rest.chunks(2) {
        let key = match &kv[0] {
            SteelVal::SymbolV(s) => s.to_string(),
            other => {
                return Err(error(format!(
                    "{fname}: option keys are symbols, got {} (accepted keys: {known})",
                    show(other)
                )))
            }
        };
        if !accepted.contains(&key.as_str()) {
            return Err(error(format!(
                "{fname}: unknown option '{key}; accepted keys: {known}"
            )));
        }
        out.push((key, kv[1].clone()));
    }
    Ok(out)
}

/// A Scheme value as a datum (symbols, numbers, strings, lists).
pub fn datum(fname: &str, v: &SteelVal) -> SResult<Datum> {
    Ok(match v {
        SteelVal::SymbolV(s) => Datum::Symbol(s.to_string()),
        SteelVal::StringV(s) => Datum::Text(s.to_string()),
        SteelVal::IntV(n) => Datum::Number(*n as f64),
        SteelVal::NumV(x) => Datum::Number(*x),
        SteelVal::ListV(l) => {
            Datum::List(l.iter().map(|x| datum(fname, x)).collect::<SResult<_>>()?)
        }
        SteelVal::BoolV(b) => Datum::Symbol(if *b { "#t" } else { "#f" }.to_string()),
        other => {
            return Err(error(format!(
                "{fname}: a description holds names, numbers and lists, got {}",
                show(other)
            )))
        }
    })
}

/// A datum as a Scheme value.
pub fn datum_value(d: &Datum) -> SteelVal {
    match d {
        Datum::Symbol(s) if s == "#t" => SteelVal::BoolV(true),
        Datum::Symbol(s) if s == "#f" => SteelVal::BoolV(false),
        Datum::Symbol(s) => symbol(s),
        Datum::Text(s) => SteelVal::StringV(s.as_str().into()),
        Datum::Number(x) => SteelVal::NumV(*x),
        Datum::List(items) => make_list(items.iter().map(datum_value).collect()),
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn arity_signatures() {
        assert_eq!(arity_of("world object"), (2, Some(2)));
        assert_eq!(arity_of("x y z [yaw]"), (3, Some(4)));
        assert_eq!(arity_of("world type name pose . options"), (4, None));
        assert_eq!(arity_of(""), (0, Some(0)));
    }
}
