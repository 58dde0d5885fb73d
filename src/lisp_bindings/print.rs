//! Printing Scheme values the way Scheme users read them: `#t`/`#f`, `(a . b)`,
//! `"strings"` with escapes, `_.0`, and `#<world 3 objects: ...>` for worlds.

use steel::gc::ShareableMut;
use steel::rvals::SteelVal;

/// `write` style: strings quoted, characters as `#\a`.
pub fn write_value(v: &SteelVal) -> String {
    let mut out = String::new();
    write_into(&mut out, v, true, None);
    out
}

/// `write` style with floats rounded to `digits` decimals, as the REPL prints results:
/// `((1.2 0.5 0.9) (0.0 0.0 0.2474 0.9689))`. Numbers below 0.001 keep four significant
/// digits (`1.234e-5`), so nothing small prints as zero.
pub fn write_readable(v: &SteelVal, digits: usize) -> String {
    let mut out = String::new();
    write_into(&mut out, v, true, Some(digits));
    out
}

/// `x` rounded to `digits` decimals, trailing zeros dropped (`0.5`, `1.0`, `0.2474`).
pub fn rounded(x: f64, digits: usize) -> String {
    if !x.is_finite() || x == 0.0 || x.abs() >= 1e9 {
        return float(x);
    }
    if x.abs() < 1e-3 {
        return format!("{x:.3e}");
    }
    let s = format!("{x:.digits$}");
    let s = s.trim_end_matches('0');
    if s.ends_with('.') {
        format!("{s}0")
    } else {
        s.to_string()
    }
}

/// `display` style: strings and characters raw.
pub fn display_value(v: &SteelVal) -> String {
    let mut out = String::new();
    write_into(&mut out, v, false, None);
    out
}

/// A float as Scheme prints it: `1.0`, `0.25`, `1e-07`, `+inf.0`, `+nan.0`.
pub fn float(x: f64) -> String {
    if x.is_nan() {
        "+nan.0".into()
    } else if x.is_infinite() {
        if x > 0.0 { "+inf.0" } else { "-inf.0" }.into()
    } else {
        format!("{x:?}")
    }
}

/// How deep a value is printed before the rest is `...`: a list nested a million deep
/// (which a plan can build in a loop) would otherwise overflow the machine's stack here.
const MAX_PRINT_DEPTH: usize = 500;

thread_local! {
    static PRINT_DEPTH: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

fn write_into(out: &mut String, v: &SteelVal, quoted: bool, digits: Option<usize>) {
    let depth = PRINT_DEPTH.with(|d| d.get());
    if depth >= MAX_PRINT_DEPTH {
        out.push_str("...");
        return;
    }
    // Restored on the way out, a panic's too.
    struct Restore(usize);
    impl Drop for Restore {
        fn drop(&mut self) {
            PRINT_DEPTH.with(|d| d.set(self.0));
        }
    }
    let _restore = Restore(depth);
    PRINT_DEPTH.with(|d| d.set(depth + 1));
    write_shallow(out, v, quoted, digits);
}

fn write_shallow(out: &mut String, v: &SteelVal, quoted: bool, digits: Option<usize>) {
    match v {
        SteelVal::BoolV(true) => out.push_str("#t"),
        SteelVal::BoolV(false) => out.push_str("#f"),
        SteelVal::NumV(x) => match digits {
            Some(d) => out.push_str(&rounded(*x, d)),
            None => out.push_str(&float(*x)),
        },
        SteelVal::IntV(i) => out.push_str(&i.to_string()),
        SteelVal::Rational(r) => out.push_str(&format!("{}/{}", r.numer(), r.denom())),
        SteelVal::BigNum(b) => out.push_str(&b.to_string()),
        SteelVal::CharV(c) => {
            if quoted {
                match c {
                    ' ' => out.push_str("#\\space"),
                    '\n' => out.push_str("#\\newline"),
                    '\t' => out.push_str("#\\tab"),
                    c => {
                        out.push_str("#\\");
                        out.push(*c);
                    }
                }
            } else {
                out.push(*c)
            }
        }
        SteelVal::StringV(s) => {
            if quoted {
                out.push('"');
                for c in s.chars() {
                    match c {
                        '"' => out.push_str("\\\""),
                        '\\' => out.push_str("\\\\"),
                        '\n' => out.push_str("\\n"),
                        '\t' => out.push_str("\\t"),
                        c => out.push(c),
                    }
                }
                out.push('"');
            } else {
                out.push_str(s)
            }
        }
        SteelVal::SymbolV(s) => out.push_str(s),
        SteelVal::Void => {}
        SteelVal::ListV(l) => {
            out.push('(');
            for (k, x) in l.iter().enumerate() {
                if k > 0 {
                    out.push(' ');
                }
                write_into(out, x, quoted, digits);
            }
            out.push(')');
        }
        SteelVal::Pair(_) => {
            out.push('(');
            let mut cur = v.clone();
            let mut first = true;
            loop {
                match &cur {
                    SteelVal::Pair(p) => {
                        if !first {
                            out.push(' ');
                        }
                        first = false;
                        write_into(out, p.car_ref(), quoted, digits);
                        let next = p.cdr();
                        cur = next;
                    }
                    SteelVal::ListV(l) => {
                        for x in l.iter() {
                            out.push(' ');
                            write_into(out, x, quoted, digits);
                        }
                        break;
                    }
                    other => {
                        out.push_str(" . ");
                        write_into(out, other, quoted, digits);
                        break;
                    }
                }
            }
            out.push(')');
        }
        SteelVal::VectorV(vs) => {
            out.push_str("#(");
            for (k, x) in vs.iter().enumerate() {
                if k > 0 {
                    out.push(' ');
                }
                write_into(out, x, quoted, digits);
            }
            out.push(')');
        }
        SteelVal::Custom(c) => match c.read().display() {
            Ok(s) => out.push_str(&s),
            Err(_) => out.push_str("#<custom>"),
        },
        // The plan language's failures (lib/designators.scm's `%failure` struct: kind,
        // designator, message, step) print as what they say.
        SteelVal::CustomStruct(s) if s.name().resolve() == "%failure" => {
            out.push_str("#<failure ");
            if let Some(kind) = s.get_index(0) {
                write_into(out, kind, false, digits);
            }
            if let Some(SteelVal::StringV(m)) = s.get_index(2) {
                out.push_str(": ");
                out.push_str(m);
            }
            out.push('>');
        }
        SteelVal::CustomStruct(s) => {
            out.push_str("#<");
            out.push_str(s.name().resolve());
            out.push('>');
        }
        SteelVal::Closure(_)
        | SteelVal::FuncV(_)
        | SteelVal::BoxedFunction(_)
        | SteelVal::MutFunc(_)
        | SteelVal::BuiltIn(_) => out.push_str("#<procedure>"),
        other => out.push_str(&other.to_string()),
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn floats_print_as_scheme_reads_them() {
        assert_eq!(float(1.0), "1.0");
        assert_eq!(float(0.25), "0.25");
        assert_eq!(float(f64::NAN), "+nan.0");
        assert_eq!(float(f64::NEG_INFINITY), "-inf.0");
    }

    #[test]
    fn readable_floats_are_rounded_but_never_hidden() {
        assert_eq!(rounded(0.24740395925452294, 4), "0.2474");
        assert_eq!(rounded(1.0, 4), "1.0");
        assert_eq!(rounded(-2.5, 4), "-2.5");
        assert_eq!(rounded(0.99999, 4), "1.0");
        assert_eq!(rounded(1.234e-5, 4), "1.234e-5");
        assert_eq!(rounded(0.0, 4), "0.0");
        assert_eq!(rounded(f64::NAN, 4), "+nan.0");
        assert_eq!(rounded(3e12, 4), "3000000000000.0");
    }
}
