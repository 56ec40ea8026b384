//! What the code panel's listings do when they run in the book's project
//! (the model in `book.rs`), checked on their text: nothing used before the
//! book's start-up order makes it, no descriptor written outside its heap,
//! every file LoadTextures loads shipped by the book or written by the
//! texconv step (with the images the view needs), every view's format and
//! mip range inside the resource it views, every HLSL item in the file the
//! book has it in without taking another item's register, the materials the
//! render items use all there, and cbPerObject filled in full.

mod descriptors;
mod files;
mod hlsl;
mod materials;

use super::book;
use descriptors::{check_descriptors, heap_sizes};
use files::{check_files, check_views, commands, loads, resources};
use hlsl::check_hlsl;
use materials::{check_materials, check_object_constants};
use std::collections::BTreeMap;
use texel_core::lecture::code_path::{CodeFacts, Demo, Language, Listing, Placement};

/// Code without `//` comments, line by line, trimmed.
fn code_lines(text: &str) -> impl Iterator<Item = &str> {
    text.lines().map(|line| line.split("//").next().unwrap_or("").trim()).filter(|line| !line.is_empty())
}

/// The statements of `code`, comments removed: a statement split over lines
/// (arguments continued on the next) joined into one; `for`/`if` headers and
/// braces stay lines of their own.
fn statements(code: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut open = false;
    for line in code_lines(code) {
        if open && let Some(last) = out.last_mut() {
            last.push(' ');
            last.push_str(line);
        } else {
            out.push(line.to_owned());
        }
        let last = out.last().map(String::as_str).unwrap_or("");
        open = !(last.ends_with([';', '{', '}'])
            || last.starts_with("for (")
            || last.starts_with("if (")
            || last.starts_with('#'))
            && last.matches('(').count() > last.matches(')').count();
    }
    out
}

/// The identifiers in `line` that name members (`mSrvDescriptorHeap`).
fn members(line: &str) -> Vec<&str> {
    line.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .filter(|w| {
            let mut chars = w.chars();
            chars.next() == Some('m') && chars.next().is_some_and(|c| c.is_ascii_uppercase() || c.is_ascii_digit())
        })
        .collect()
}

/// One function's code in a listing: the book's function it is in (or is) and its statements.
#[derive(Clone, Debug)]
pub struct Function {
    pub name: String,
    pub code: String,
}

/// The functions of a C++ listing: its `In` parts, and each definition of a
/// file-scope part (`void CrateApp::LoadTextures()` .. its closing `}`).
pub fn functions(listing: &Listing) -> Vec<Function> {
    let mut out = Vec::new();
    for part in &listing.parts {
        match part.placement {
            Placement::In { function, .. } => out.push(Function { name: function.to_owned(), code: part.code.clone() }),
            Placement::File => {
                let mut current: Option<Function> = None;
                for line in part.code.lines() {
                    if let Some(f) = current.as_mut() {
                        if line == "}" {
                            out.extend(current.take());
                        } else {
                            f.code.push_str(line);
                            f.code.push('\n');
                        }
                        continue;
                    }
                    let head = line.split("//").next().unwrap_or("");
                    if !line.starts_with(' ')
                        && head.contains("::")
                        && head.contains('(')
                        && !head.trim_end().ends_with(';')
                    {
                        let name = head.split('(').next().unwrap_or("").rsplit("::").next().unwrap_or("").trim();
                        current = Some(Function { name: name.to_owned(), code: String::new() });
                    }
                }
            }
            _ => {}
        }
    }
    out
}

fn position(order: &[&str], function: &str) -> usize {
    let function = match function {
        "GetStaticSamplers" => "BuildRootSignature",
        other => other,
    };
    order.iter().position(|f| *f == function).unwrap_or(order.len())
}

/// The members `line` gives a value: `mX = ...`, `mX[...] = ...`, `IID_PPV_ARGS(&mX)`, `IID_PPV_ARGS(mX.GetAddressOf())`.
fn made_on(line: &str) -> Vec<String> {
    let mut made = Vec::new();
    if let Some((left, right)) = line.split_once('=')
        && !right.starts_with('=')
        && !left.ends_with(['!', '<', '>', '='])
    {
        let target = left.trim().split('[').next().unwrap_or("").trim();
        if members(target).len() == 1 && members(target)[0] == target {
            made.push(target.to_owned());
        }
    }
    for pattern in ["IID_PPV_ARGS(&", "IID_PPV_ARGS("] {
        if let Some(rest) = line.split(pattern).nth(1) {
            let name = rest.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).next().unwrap_or("");
            if members(name).len() == 1 {
                made.push(name.to_owned());
            }
        }
    }
    made
}

/// Nothing is used before the book's start-up order makes it.
fn check_order(demo: Demo, program: &[Function], declared: &[String], problems: &mut Vec<String>) {
    let order = book::call_order(demo);
    let mut made: BTreeMap<String, usize> = BTreeMap::new();
    for f in program {
        for line in code_lines(&f.code) {
            for m in made_on(line) {
                let at = position(&order, &f.name);
                made.entry(m).and_modify(|p| *p = (*p).min(at)).or_insert(at);
            }
        }
    }
    for f in program {
        let at = position(&order, &f.name);
        for line in code_lines(&f.code) {
            let here = made_on(line);
            for m in members(line) {
                if here.iter().any(|h| h == m) {
                    continue;
                }
                let book = book::made_by(demo, m).map(|f| position(&order, f));
                let first = match (book, made.get(m)) {
                    (Some(b), Some(l)) => b.min(*l),
                    (Some(b), None) => b,
                    (None, Some(l)) => *l,
                    (None, None) => {
                        if declared.iter().any(|d| d == m) {
                            problems.push(format!("{} uses {m}, which nothing gives a value", f.name));
                        }
                        continue;
                    }
                };
                if first > at && first < order.len() {
                    problems.push(format!(
                        "{} uses {m} before the book's start-up makes it: {} runs first, {} only later ({})",
                        f.name,
                        f.name,
                        order[first],
                        order.join(" -> ")
                    ));
                }
            }
        }
    }
}

/// Everything a case's code does wrong in the book's project: `program` is
/// the case's C++ steps together, `steps` each C++ step alone (pasted into
/// the book's project by itself), `hlsl` every HLSL listing, `commands` the
/// texconv step, `others` the C++ of the panels beside the steps.
pub fn problems(
    demo: Demo,
    facts: &CodeFacts,
    program: &Listing,
    steps: &[&Listing],
    hlsl: &[&Listing],
    command: Option<&Listing>,
    others: &[&Listing],
) -> Vec<String> {
    let mut problems = Vec::new();
    let functions_of = functions(program);
    let declared: Vec<String> = program
        .parts
        .iter()
        .filter(|p| matches!(p.placement, Placement::Member { .. }))
        .flat_map(|p| {
            p.code
                .lines()
                .filter_map(|l| code_lines(l).next().map(members))
                .flatten()
                .map(str::to_owned)
                .collect::<Vec<_>>()
        })
        .collect();
    check_order(demo, &functions_of, &declared, &mut problems);
    let srv_written = check_descriptors(demo, &functions_of, &mut problems);
    let written = command.map(commands).unwrap_or_default();
    check_files(&functions_of, &written, facts, &mut problems);
    let book_loads: Vec<(String, String)> =
        book::textures(demo).iter().map(|(k, f)| ((*k).to_owned(), (*f).to_owned())).collect();
    let program_loads = loads(&functions_of).unwrap_or_else(|| book_loads.clone());
    let all = resources(demo, &program_loads, &written, facts);
    for f in functions_of.iter().filter(|f| f.name == "BuildDescriptorHeaps") {
        check_views(f, &all, "the steps together", &mut problems);
    }
    // Each step alone in the book's project: the book's textures where the step does not load its own.
    for step in steps {
        let own = functions(step);
        let step_loads = loads(&own).unwrap_or_else(|| book_loads.clone());
        let lone = resources(demo, &step_loads, &BTreeMap::new(), facts);
        for f in own.iter().filter(|f| f.name == "BuildDescriptorHeaps") {
            check_views(f, &lone, "the SRV step alone", &mut problems);
        }
    }
    let table = code_lines(&program.text())
        .find_map(|l| l.strip_prefix("texTable1.Init(D3D12_DESCRIPTOR_RANGE_TYPE_SRV,"))
        .and_then(|r| r.split(',').next()?.trim().parse().ok())
        .unwrap_or(10);
    for listing in hlsl {
        check_hlsl(demo, listing, table, &mut problems);
    }
    let sizes = heap_sizes(demo, &functions_of);
    check_materials(
        demo,
        &functions_of,
        srv_written.as_deref(),
        sizes.get("mSrvDescriptorHeap").copied().flatten(),
        &mut problems,
    );
    check_object_constants(demo, program, &mut problems);
    for listing in others.iter().filter(|l| l.language == Language::Cpp) {
        check_object_constants(demo, listing, &mut problems);
        // A panel's lines (the texture transforms') in their functions, in the book's order too.
        check_order(demo, &functions(listing), &declared, &mut problems);
    }
    problems.sort();
    problems.dedup();
    problems
}
