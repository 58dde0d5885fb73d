//! S-expression data: the written form of a robot description, read from the files spatula
//! ships and from Scheme values, and printed back.

use std::fmt;

/// A symbol, a number, a string or a list of data.
#[derive(Clone, Debug, PartialEq)]
pub enum Datum {
    /// A bare name: `right`, `+x`, `panda_link0`.
    Symbol(String),
    /// A number.
    Number(f64),
    /// A string (a file name).
    Text(String),
    /// A parenthesised list.
    List(Vec<Datum>),
}

impl Datum {
    /// A symbol.
    pub fn sym(s: &str) -> Datum {
        Datum::Symbol(s.to_string())
    }

    /// `(head items...)`.
    pub fn form(head: &str, items: impl IntoIterator<Item = Datum>) -> Datum {
        Datum::List(std::iter::once(Datum::sym(head)).chain(items).collect())
    }

    /// The symbol's name, if it is one.
    pub fn symbol(&self) -> Option<&str> {
        match self {
            Datum::Symbol(s) => Some(s),
            _ => None,
        }
    }

    /// The number, if it is one.
    pub fn number(&self) -> Option<f64> {
        match self {
            Datum::Number(v) => Some(*v),
            _ => None,
        }
    }

    /// The items, if it is a list.
    pub fn items(&self) -> Option<&[Datum]> {
        match self {
            Datum::List(v) => Some(v),
            _ => None,
        }
    }

    /// For a list starting with a symbol: that symbol and the rest.
    pub fn head(&self) -> Option<(&str, &[Datum])> {
        let items = self.items()?;
        Some((items.first()?.symbol()?, &items[1..]))
    }

    /// Reads one datum from `text` (`'x` reads as `(quote x)`, except that a leading `'` on
    /// the whole text is dropped; `;` starts a comment).
    pub fn parse(text: &str) -> Result<Datum, String> {
        let mut r = Reader {
            chars: text.char_indices().peekable(),
            text,
            line: 1,
        };
        r.skip();
        if r.chars.peek().is_some_and(|(_, c)| *c == '\'') {
            r.chars.next();
        }
        let d = r.datum()?;
        r.skip();
        if let Some((_, c)) = r.chars.peek() {
            return Err(format!("line {}: `{c}` after the end of the form", r.line));
        }
        Ok(d)
    }

    /// The datum printed over several lines: each sub-form of a top-level form on its own
    /// line, indented.
    pub fn pretty(&self) -> String {
        match self.items() {
            Some(items) if items.len() > 1 => {
                let mut s = format!("({}", items[0]);
                for i in &items[1..] {
                    s.push_str("\n  ");
                    s.push_str(&i.to_string());
                }
                s.push(')');
                s
            }
            _ => self.to_string(),
        }
    }
}

impl fmt::Display for Datum {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Datum::Symbol(s) => f.write_str(s),
            Datum::Number(v) => {
                if v.fract() == 0.0 && v.abs() < 1e15 {
                    write!(f, "{v:.1}")
                } else {
                    write!(f, "{v}")
                }
            }
            Datum::Text(s) => write!(f, "{s:?}"),
            Datum::List(items) if items.len() == 2 && items[0] == Datum::sym("quote") => {
                write!(f, "'{}", items[1])
            }
            Datum::List(items) => {
                f.write_str("(")?;
                for (k, i) in items.iter().enumerate() {
                    if k > 0 {
                        f.write_str(" ")?;
                    }
                    write!(f, "{i}")?;
                }
                f.write_str(")")
            }
        }
    }
}

struct Reader<'a> {
    chars: std::iter::Peekable<std::str::CharIndices<'a>>,
    text: &'a str,
    line: usize,
}

impl Reader<'_> {
    fn skip(&mut self) {
        while let Some(&(_, c)) = self.chars.peek() {
            if c == ';' {
                for (_, c) in self.chars.by_ref() {
                    if c == '\n' {
                        self.line += 1;
                        break;
                    }
                }
            } else if c.is_whitespace() {
                if c == '\n' {
                    self.line += 1;
                }
                self.chars.next();
            } else {
                break;
            }
        }
    }

    fn datum(&mut self) -> Result<Datum, String> {
        self.skip();
        let Some(&(start, c)) = self.chars.peek() else {
            return Err(format!(
                "line {}: the text ends where a value should be",
                self.line
            ));
        };
        match c {
            '(' => {
                let line = self.line;
                self.chars.next();
                let mut items = Vec::new();
                loop {
                    self.skip();
                    match self.chars.peek() {
                        None => return Err(format!("line {line}: this `(` is never closed")),
                        Some((_, ')')) => {
                            self.chars.next();
                            return Ok(Datum::List(items));
                        }
                        _ => items.push(self.datum()?),
                    }
                }
            }
            ')' => Err(format!("line {}: a `)` with no `(` before it", self.line)),
            '\'' => {
                self.chars.next();
                Ok(Datum::List(vec![Datum::sym("quote"), self.datum()?]))
            }
            '"' => {
                self.chars.next();
                let mut s = String::new();
                for (_, c) in self.chars.by_ref() {
                    if c == '"' {
                        return Ok(Datum::Text(s));
                    }
                    s.push(c);
                }
                Err(format!("line {}: a string that is never closed", self.line))
            }
            _ => {
                let mut end = start;
                while let Some(&(i, c)) = self.chars.peek() {
                    if c.is_whitespace() || c == '(' || c == ')' || c == ';' {
                        break;
                    }
                    end = i + c.len_utf8();
                    self.chars.next();
                }
                let word = &self.text[start..end];
                Ok(match word.parse::<f64>() {
                    Ok(v) if v.is_finite() && !word.starts_with('+') => Datum::Number(v),
                    Ok(v)
                        if v.is_finite()
                            && word[1..].starts_with(|c: char| c.is_ascii_digit() || c == '.') =>
                    {
                        Datum::Number(v)
                    }
                    _ => Datum::Symbol(word.to_string()),
                })
            }
        }
    }
}

#[cfg(test)]
mod test {
    use super::*;

    #[test]
    fn reads_and_prints_a_form() {
        let d =
            Datum::parse("'(arm right ; the right arm\n (approach x) (open 0.548) (name \"a b\"))")
                .unwrap();
        assert_eq!(
            d.to_string(),
            "(arm right (approach x) (open 0.548) (name \"a b\"))"
        );
        assert_eq!(d.head().unwrap().0, "arm");
        assert_eq!(
            Datum::parse("(a -1 +2 -z)").unwrap().to_string(),
            "(a -1.0 2.0 -z)"
        );
        assert_eq!(
            Datum::parse("(a\n(b").unwrap_err(),
            "line 2: this `(` is never closed"
        );
        assert!(Datum::parse("(a) b").unwrap_err().contains("after the end"));
        let q = Datum::parse("(on 'counter)").unwrap();
        assert_eq!(
            q.items().unwrap()[1],
            Datum::form("quote", [Datum::sym("counter")])
        );
        assert_eq!(q.to_string(), "(on 'counter)");
    }
}
