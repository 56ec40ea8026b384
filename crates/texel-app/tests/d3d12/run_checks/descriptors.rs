//! The descriptors the listings write, followed from their handles into
//! their heaps, against the heaps' sizes (the listing's or the book's).

use super::{Function, code_lines, position, statements};
use crate::d3d12::book::{self, Heap};
use std::collections::BTreeMap;
use texel_core::lecture::code_path::Demo;

/// `SwapChainBufferCount + 1`, `2`.
fn eval(expression: &str) -> Option<i64> {
    expression
        .split('+')
        .map(|term| match term.trim() {
            "SwapChainBufferCount" => Some(i64::from(book::SWAP_CHAIN_BUFFER_COUNT)),
            number => number.trim_end_matches('u').parse::<i64>().ok(),
        })
        .sum()
}

/// The heap a handle expression starts in and its offset.
fn handle_start(expression: &str) -> Option<(Heap, i64)> {
    let (heap, rest) = expression.split_once("->GetCPUDescriptorHandleForHeapStart()")?;
    let heap = Heap::from_member(heap.trim().rsplit(['(', ' ']).next().unwrap_or(""))?;
    let args: Vec<&str> = rest.trim_start_matches(',').split(',').map(str::trim).collect();
    let offset = match args.first() {
        Some(a) if !a.is_empty() && !a.starts_with(')') => eval(a.trim_end_matches([')', ';']))?,
        _ => 0,
    };
    Some((heap, offset))
}

/// The descriptors a function writes, in (heap, slot, what) form: the
/// handles followed through declarations, assignments and `Offset`, loops over
/// an initialised vector run once per element.
#[derive(Default)]
struct Descriptors {
    handles: BTreeMap<String, (Heap, i64)>,
    /// (heap, slot, what, where; or the problem with it where it is written into a heap of another kind).
    written: Vec<(Heap, i64, &'static str, Result<String, String>)>,
    vectors: BTreeMap<String, i64>,
}

impl Descriptors {
    fn run(&mut self, lines: &[&str], function: &str) {
        let mut i = 0;
        while i < lines.len() {
            let line = lines[i];
            if let Some((name, _)) =
                line.split_once("> ").and_then(|(_, r)| r.split_once(" =")).filter(|_| line.starts_with("std::vector<"))
            {
                let mut count = 0;
                let mut j = i + 1;
                while j < lines.len() && !lines[j].starts_with("};") {
                    count += i64::from(lines[j].contains("->Resource"));
                    j += 1;
                }
                self.vectors.insert(name.trim().to_owned(), count);
            }
            if line.starts_with("for (") {
                let times = self
                    .vectors
                    .iter()
                    .find(|(v, _)| line.contains(&format!("{v}.size()")))
                    .map(|(_, n)| *n)
                    .unwrap_or(1);
                let mut depth = 0;
                let mut j = i + 1;
                let start = j + 1;
                while j < lines.len() {
                    depth += lines[j].matches('{').count() as i64 - lines[j].matches('}').count() as i64;
                    if depth == 0 {
                        break;
                    }
                    j += 1;
                }
                let body: Vec<&str> = lines[start.min(j)..j].to_vec();
                for _ in 0..times {
                    self.run(&body, function);
                }
                i = j + 1;
                continue;
            }
            self.line(line, function);
            i += 1;
        }
    }

    fn line(&mut self, line: &str, function: &str) {
        // `CD3DX12_CPU_DESCRIPTOR_HANDLE name(start...)` and `name = CD3DX12_CPU_DESCRIPTOR_HANDLE(start...)`.
        if let Some(rest) = line.strip_prefix("CD3DX12_CPU_DESCRIPTOR_HANDLE ")
            && let Some((name, args)) = rest.split_once('(')
            && let Some(start) = handle_start(args)
        {
            self.handles.insert(name.trim().to_owned(), start);
        }
        if let Some((name, rest)) = line.split_once("= CD3DX12_CPU_DESCRIPTOR_HANDLE(")
            && let Some(start) = handle_start(rest)
        {
            self.handles.insert(name.trim().to_owned(), start);
        }
        if let Some((name, rest)) = line.split_once(".Offset(")
            && let Some(handle) = self.handles.get_mut(name.trim())
            && let Some(k) = eval(rest.split(',').next().unwrap_or(""))
        {
            handle.1 += k;
        }
        for (call, what, heap) in [
            ("CreateRenderTargetView(", "an RTV", Heap::Rtv),
            ("CreateDepthStencilView(", "a DSV", Heap::Dsv),
            ("CreateShaderResourceView(", "an SRV", Heap::Srv),
            ("CreateSampler(", "a sampler", Heap::Sampler),
        ] {
            let Some(args) = line.split(call).nth(1) else { continue };
            let target = args.rsplit_once(',').map(|(_, t)| t).unwrap_or(args).trim().trim_end_matches(';');
            let target = target.strip_suffix(')').unwrap_or(target).trim();
            let at = self.handles.get(target).copied().or_else(|| handle_start(target));
            match at {
                Some((into, slot)) => {
                    if into != heap {
                        self.written.push((
                            into,
                            slot,
                            what,
                            Err(format!("{function} writes {what} into {}", into.member())),
                        ));
                    } else {
                        self.written.push((into, slot, what, Ok(format!("{function}: {line}"))));
                    }
                }
                None => self.written.push((
                    heap,
                    -1,
                    what,
                    Ok(format!("{function}: {what} into a handle not followed ({target})")),
                )),
            }
        }
    }
}

/// `name.NumDescriptors = N` in the function `function` of the program, if the program has it.
fn listing_heap_size(program: &[Function], function: &str, desc: &str) -> Option<Option<i64>> {
    let f = program.iter().find(|f| f.name == function)?;
    Some(
        code_lines(&f.code)
            .find_map(|l| l.strip_prefix(&format!("{desc}.NumDescriptors")))
            .and_then(|rest| eval(rest.trim_start().strip_prefix('=')?.trim().trim_end_matches(';'))),
    )
}

/// The heaps' sizes in the program: its override of CreateRtvAndDsvDescriptorHeaps and its BuildDescriptorHeaps, or the book's.
pub(super) fn heap_sizes(demo: Demo, program: &[Function]) -> BTreeMap<&'static str, Option<i64>> {
    let mut sizes = BTreeMap::new();
    for (heap, function, desc) in [
        (Heap::Rtv, "CreateRtvAndDsvDescriptorHeaps", "rtvHeapDesc"),
        (Heap::Dsv, "CreateRtvAndDsvDescriptorHeaps", "dsvHeapDesc"),
        (Heap::Srv, "BuildDescriptorHeaps", "srvHeapDesc"),
        (Heap::Sampler, "BuildDescriptorHeaps", "samplerHeapDesc"),
    ] {
        let size = match listing_heap_size(program, function, desc) {
            Some(Some(n)) => Some(n),
            _ => book::heap_size(demo, heap).map(i64::from),
        };
        sizes.insert(heap.member(), size);
    }
    sizes
}

/// No descriptor is written outside its heap or into a heap of another kind; returns the SRV slots written.
pub(super) fn check_descriptors(demo: Demo, program: &[Function], problems: &mut Vec<String>) -> Option<Vec<i64>> {
    let sizes = heap_sizes(demo, program);
    let mut d = Descriptors::default();
    // The framework's own: D3DApp::OnResize writes the swap chain's RTVs and the depth buffer's DSV.
    for slot in 0..i64::from(book::SWAP_CHAIN_BUFFER_COUNT) {
        d.written.push((Heap::Rtv, slot, "an RTV", Ok("D3DApp::OnResize".to_owned())));
    }
    d.written.push((Heap::Dsv, 0, "a DSV", Ok("D3DApp::OnResize".to_owned())));
    let order = book::call_order(demo);
    let mut sorted: Vec<&Function> = program.iter().collect();
    sorted.sort_by_key(|f| position(&order, &f.name));
    for f in sorted {
        let statements = statements(&f.code);
        let lines: Vec<&str> = statements.iter().map(String::as_str).collect();
        d.run(&lines, &f.name);
    }
    for (heap, slot, what, wrote) in &d.written {
        let line = match wrote {
            Ok(line) => line,
            Err(problem) => {
                problems.push(problem.clone());
                continue;
            }
        };
        match sizes.get(heap.member()).copied().flatten() {
            None => problems.push(format!("{what} is written into {}, which nothing makes ({line})", heap.member())),
            Some(size) if *slot < 0 || *slot >= size => problems.push(format!(
                "{what} is written at slot {slot} of {}, which holds {size} descriptors ({line})",
                heap.member()
            )),
            Some(_) => {}
        }
    }
    let srv: Vec<i64> = d.written.iter().filter(|(h, ..)| *h == Heap::Srv).map(|(_, s, ..)| *s).collect();
    program.iter().any(|f| f.name == "BuildDescriptorHeaps").then_some(srv)
}
