//! Filling the catalogues' templates: `{0}`, `{1}`, ... replaced by values,
//! so a sentence can put its numbers where its language wants them. The
//! same rules as texel-app's `i18n::fill`, for the words texel-core makes.

use std::fmt::Write as _;

/// `template` with each `{n}` replaced by `args[n]` (formatted with
/// `Display`). A placeholder without an argument, and any other brace,
/// stays as it is.
pub fn fill(template: &str, args: &[&dyn std::fmt::Display]) -> String {
    let mut out = String::with_capacity(template.len() + 16 * args.len());
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        let digits = after.bytes().take_while(u8::is_ascii_digit).count();
        let arg = (digits > 0 && after[digits..].starts_with('}'))
            .then(|| after[..digits].parse::<usize>().ok())
            .flatten()
            .and_then(|index| args.get(index));
        match arg {
            Some(arg) => {
                let _ = write!(out, "{arg}");
                rest = &after[digits + 1..];
            }
            None => {
                out.push('{');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn placeholders_take_their_values_in_any_order() {
        assert_eq!(fill("{1} x {0}", &[&4, &"2.5"]), "2.5 x 4");
        assert_eq!(fill("{0} and {0}", &[&8]), "8 and 8");
        assert_eq!(fill("{2} {x} {} {0", &[&1]), "{2} {x} {} {0");
        assert_eq!(fill("밉 {0}개", &[&9]), "밉 9개");
    }
}
