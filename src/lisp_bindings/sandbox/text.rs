//! The check of a sandboxed session's text before it is compiled ([`check_source`]), and
//! of the datum its `eval` is given ([`check_datum`]): what Steel would run while
//! compiling, and names reserved to Steel and spatula, are refused; so are nesting and
//! sizes the compiler could not be interrupted in.

use steel::rvals::SteelVal;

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

/// Why `word` may not appear in a sandboxed text, if it may not.
fn refused_word(word: &str) -> Option<String> {
    // Anywhere in the word: Steel reads `+%-builtin-module-x` and `x\"` as one name.
    let reserved = word.contains("#%")
        || word.starts_with("##")
        || word.contains('|')
        || word.contains('\\')
        || word.contains("__%#__")
        || word.contains("__module-")
        || word.contains("%-builtin-module-")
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

/// One token of Scheme text as Steel's own lexer reads it (the gate reads the text as the
/// compiler will: escaped `|names|`, backslashes, `+name` split in two, datum comments).
#[derive(Debug, PartialEq)]
enum Token {
    Open,
    Close,
    /// A name, as Steel reads it.
    Word(String),
    /// `define-syntax`.
    DefineSyntax,
    /// `syntax-rules`.
    SyntaxRules,
    /// `#'`, `#``, `#,`, `#,@`: syntax objects.
    SyntaxQuote,
    /// Anything else: numbers, strings, characters, booleans, keywords, quotes.
    Other,
}

/// The tokens of `text`, comments dropped; `Err` where Steel's lexer stops.
fn tokens(text: &str) -> Result<Vec<Token>, String> {
    use steel::parser::tokens::TokenType as T;
    let mut out = Vec::new();
    for t in steel::parser::lexer::TokenStream::new(text, true, None) {
        let t = t.map_err(|e| {
            format!(
                "the text does not read: {:?} at `{}`",
                e.ty,
                e.source
                    .get(e.span.start as usize..e.span.end as usize)
                    .unwrap_or("")
            )
        })?;
        out.push(match t.ty {
            T::OpenParen(..) => Token::Open,
            T::CloseParen(_) => Token::Close,
            // `|define-syntax|` is the same word to the parser.
            T::Identifier(name) => match name.resolve() {
                "define-syntax" => Token::DefineSyntax,
                "syntax-rules" => Token::SyntaxRules,
                other => Token::Word(other.to_string()),
            },
            T::DefineSyntax => Token::DefineSyntax,
            T::SyntaxRules => Token::SyntaxRules,
            T::QuoteSyntax | T::QuasiQuoteSyntax | T::UnquoteSyntax | T::UnquoteSpliceSyntax => {
                Token::SyntaxQuote
            }
            _ => Token::Other,
        });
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
            Token::SyntaxQuote => {
                return Err(
                    "syntax quotes (#', #`, #,) make syntax objects, which only procedural macros use; a sandboxed session has none"
                        .to_string(),
                )
            }
            Token::Word(w) => {
                if let Some(why) = refused_word(w) {
                    return Err(why);
                }
            }
            // A macro is defined only by a top-level `(define-syntax name (syntax-rules
            // ...))`: a `define-syntax` a macro expands to goes to Steel's macro engine,
            // which runs its templates with the real functions.
            Token::DefineSyntax | Token::SyntaxRules => {
                let top_level = match t {
                    Token::DefineSyntax => {
                        depth == 1
                            && k > 0
                            && tokens[k - 1] == Token::Open
                            && matches!(
                                tokens.get(k + 1..k + 4),
                                Some([Token::Word(_), Token::Open, Token::SyntaxRules])
                            )
                    }
                    _ => {
                        depth == 2
                            && k >= 4
                            && matches!(
                                &tokens[k - 4..k],
                                [Token::Open, Token::DefineSyntax, Token::Word(_), Token::Open]
                            )
                    }
                };
                if !top_level {
                    let w = if *t == Token::DefineSyntax {
                        "define-syntax"
                    } else {
                        "syntax-rules"
                    };
                    return Err(format!(
                        "`{w}`: a sandboxed session defines macros only as (define-syntax name (syntax-rules ...)) at the top level, never from inside another form or macro"
                    ));
                }
            }
            Token::Other => {}
        }
    }
    Ok(())
}

/// Checks a datum `eval` is given in a sandboxed session by the rules of [`check_source`]:
/// its symbols, and how deep it nests.
pub(in crate::lisp_bindings) fn check_datum(
    v: &SteelVal,
    refused: &[String],
) -> Result<(), String> {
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
            ("(|defmacro| (m s) 1)", "defmacro"),
            ("(+defmacro (m s) 1)", "defmacro"),
            ("(|define-syntax| m (lambda (s) s))", "define-syntax"),
            // Steel reads `x\"` as one name: the string that seemed to begin there does not.
            ("(define x\\\" 1) (defmacro (m s) 1) ; \"", "x\\"),
            ("(cadr (list +%-builtin-module-steel/meta))", "%-builtin-module-"),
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
            // Steel's mangled names do not even read as text.
            ("(##mm123__%#__load 1)", "does not read"),
            ("#'x", "syntax quotes"),
            ("(display \"open", "does not read"),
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
}
