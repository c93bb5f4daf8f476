//! Tokenizer of unit expressions: names, signed integers, `* / ^ ( )`.

use crate::UnitError;

/// A token of a unit expression.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Token {
    Name(String),
    Int(i32),
    Star,
    Slash,
    Caret,
    Open,
    Close,
}

/// Splits a unit expression into tokens; `+` and `-` are allowed only as the sign of an exponent.
pub(crate) fn tokenize(expr: &str) -> Result<Vec<Token>, UnitError> {
    let err = |reason: String| UnitError::Syntax {
        expr: expr.into(),
        reason,
    };
    let chars: Vec<char> = expr.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        match c {
            ' ' | '\t' => i += 1,
            '*' | '/' | '^' | '(' | ')' => {
                out.push(match c {
                    '*' => Token::Star,
                    '/' => Token::Slash,
                    '^' => Token::Caret,
                    '(' => Token::Open,
                    _ => Token::Close,
                });
                i += 1;
            }
            '+' | '-' | '0'..='9' => {
                if matches!(c, '+' | '-') && out.last() != Some(&Token::Caret) {
                    return Err(err(format!(
                        "`{c}` is allowed only as the sign of an exponent"
                    )));
                }
                let start = i;
                i += 1;
                while i < chars.len() && chars[i].is_ascii_digit() {
                    i += 1;
                }
                let text: String = chars[start..i].iter().collect();
                let n = text
                    .parse::<i32>()
                    .map_err(|_| err(format!("`{text}` is not an integer")))?;
                out.push(Token::Int(n));
            }
            c if c.is_ascii_alphabetic() => {
                let start = i;
                while i < chars.len() && chars[i].is_ascii_alphanumeric() {
                    i += 1;
                }
                out.push(Token::Name(chars[start..i].iter().collect()));
            }
            _ => return Err(err(format!("unexpected character `{c}`"))),
        }
    }
    if out.is_empty() {
        return Err(err("empty expression".into()));
    }
    Ok(out)
}
