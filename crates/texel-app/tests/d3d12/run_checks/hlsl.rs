//! The HLSL items a listing declares, against the book's shader files.

use crate::d3d12::book;
use texel_core::lecture::code_path::{Demo, Listing, Placement};

/// One HLSL item a listing declares: name, register (class, first, count, space).
/// A register range: class (`t`, `s`, `b`), first register, count, space.
type Register = (char, u32, u32, u32);

fn hlsl_items(code: &str) -> Vec<(String, Option<Register>)> {
    let mut items = Vec::new();
    for line in code.lines() {
        if line.starts_with(' ') || line.starts_with('\t') || line.starts_with('}') || line.starts_with('{') {
            continue;
        }
        let line = line.split("//").next().unwrap_or("").trim();
        if let Some(rest) = line.strip_prefix("struct ").or_else(|| line.strip_prefix("cbuffer ")) {
            let name = rest.split([' ', ':', '{', ';']).next().unwrap_or("").to_owned();
            items.push((name, register(rest)));
        } else if let Some((left, _)) = line.split_once(" : register(") {
            let name = left.split_whitespace().last().unwrap_or("");
            let (name, count) = match name.split_once('[') {
                Some((n, c)) => (n, c.trim_end_matches(']').trim().parse().unwrap_or(1)),
                None => (name, 1),
            };
            items.push((name.to_owned(), register(line).map(|(c, f, _, s)| (c, f, count, s))));
        } else if line.contains('(') && !line.ends_with(';') && !line.starts_with('#') {
            let head = line.split('(').next().unwrap_or("");
            if let Some(name) = head.split_whitespace().nth(1) {
                items.push((name.to_owned(), None));
            }
        }
    }
    items
}

fn register(text: &str) -> Option<Register> {
    let inside = text.split("register(").nth(1)?.split(')').next()?;
    let mut parts = inside.split(',').map(str::trim);
    let r = parts.next()?;
    let space = parts.next().and_then(|s| s.strip_prefix("space")).and_then(|s| s.parse().ok()).unwrap_or(0);
    let class = r.chars().next()?;
    Some((class, r[1..].parse().ok()?, 1, space))
}

/// Every HLSL item goes into the file the book has it in, as the same kind
/// of thing on the same register, and takes no register another of the
/// book's items keeps; `table` is the gTextureMaps range the root signature binds.
pub(super) fn check_hlsl(demo: Demo, listing: &Listing, table: u32, problems: &mut Vec<String>) {
    let book_items = book::shader_items(demo);
    let files = book::shader_files(demo);
    let mut declared: Vec<(String, &str, Option<Register>)> = Vec::new();
    for part in &listing.parts {
        let file = match part.placement {
            Placement::ShaderFile { file } => file,
            Placement::File => {
                problems.push(format!(
                    "an HLSL part does not say which of the book's shader files it goes in ({files:?}): {}",
                    part.code.lines().next().unwrap_or("")
                ));
                "Default.hlsl"
            }
            _ => continue,
        };
        if !files.contains(&file) {
            problems.push(format!("an HLSL part goes in {file}, which the book's {demo:?} does not have ({files:?})"));
        }
        for (name, reg) in hlsl_items(&part.code) {
            declared.push((name, file, reg));
        }
    }
    for (name, file, reg) in &declared {
        if let Some(book) = book_items.iter().find(|b| b.name == *name) {
            if book.file != *file {
                problems.push(format!(
                    "{name} is the book's {} item; the listing puts it in {file}, so it is declared twice",
                    book.file
                ));
            }
            let reg = match (name.as_str(), reg) {
                ("gTextureMaps", Some((c, f, n, s))) => {
                    if *n != table {
                        problems.push(format!(
                            "gTextureMaps[{n}] is declared, but the root signature's table binds {table} descriptors"
                        ));
                    }
                    Some((*c, *f, table, *s))
                }
                (_, r) => *r,
            };
            if let (Some(b), Some(r)) = (book.register, reg)
                && (b.0, b.1, b.3) != (r.0, r.1, r.3)
            {
                problems.push(format!("{name} is at {b:?} in the book's {}, the listing puts it at {r:?}", book.file));
            }
        } else if let Some((c, f, n, s)) = reg {
            let replaced = |b: &str| declared.iter().any(|(d, ..)| d == b);
            for b in &book_items {
                let Some((bc, bf, bn, bs)) = b.register else { continue };
                if bc == *c && bs == *s && bf < f + n && *f < bf + bn && !replaced(b.name) {
                    problems
                        .push(format!("{name} takes {c}{f} (space{s}), which is the book's {} in {}", b.name, b.file));
                }
            }
        }
    }
    // What a comment says of the book's sampler declarations holds.
    let text = listing.text();
    let samplers = book_items.iter().filter(|b| b.register.is_some_and(|r| r.0 == 's')).count();
    if text.contains("declares all six static samplers") && samplers != 6 {
        problems.push(format!(
            "a comment says Default.hlsl declares all six static samplers; the book's {demo:?} declares {samplers}"
        ));
    }
}
