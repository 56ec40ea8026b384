//! What the code panel's listings do when they run in the book's project
//! (the model in `book.rs`), checked on their text: nothing used before the
//! book's start-up order makes it, no descriptor written outside its heap,
//! every file LoadTextures loads shipped by the book or written by the
//! texconv step (with the images the view needs), every view's format and
//! mip range inside the resource it views, every HLSL item in the file the
//! book has it in without taking another item's register, the materials the
//! render items use all there, and cbPerObject filled in full.

use super::book::{self, Heap};
use std::collections::BTreeMap;
use texel_core::lecture::code_path::{CodeFacts, Demo, Language, Listing, Placement, SrvDimension};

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
    written: Vec<(Heap, i64, &'static str, String)>,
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
                            format!("{function} writes {what} into {}", into.member()),
                        ));
                    } else {
                        self.written.push((into, slot, what, format!("{function}: {}", line)));
                    }
                }
                None => self.written.push((
                    heap,
                    -1,
                    what,
                    format!("{function}: {what} into a handle not followed ({target})"),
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
fn heap_sizes(demo: Demo, program: &[Function]) -> BTreeMap<&'static str, Option<i64>> {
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
fn check_descriptors(demo: Demo, program: &[Function], problems: &mut Vec<String>) -> Option<Vec<i64>> {
    let sizes = heap_sizes(demo, program);
    let mut d = Descriptors::default();
    // The framework's own: D3DApp::OnResize writes the swap chain's RTVs and the depth buffer's DSV.
    for slot in 0..i64::from(book::SWAP_CHAIN_BUFFER_COUNT) {
        d.written.push((Heap::Rtv, slot, "an RTV", "D3DApp::OnResize".to_owned()));
    }
    d.written.push((Heap::Dsv, 0, "a DSV", "D3DApp::OnResize".to_owned()));
    let order = book::call_order(demo);
    let mut sorted: Vec<&Function> = program.iter().collect();
    sorted.sort_by_key(|f| position(&order, &f.name));
    for f in sorted {
        let statements = statements(&f.code);
        let lines: Vec<&str> = statements.iter().map(String::as_str).collect();
        d.run(&lines, &f.name);
    }
    for (heap, slot, what, line) in &d.written {
        if line.contains(" writes ") && line.contains(" into ") && !line.contains(':') {
            problems.push(line.clone());
            continue;
        }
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

/// The files a LoadTextures loads: (key, file without `.dds`).
fn loads(program: &[Function]) -> Option<Vec<(String, String)>> {
    let f = program.iter().find(|f| f.name == "LoadTextures")?;
    let mut names: BTreeMap<String, String> = BTreeMap::new();
    let mut files = Vec::new();
    for line in code_lines(&f.code) {
        if let Some((var, rest)) = line.split_once("->Name = \"") {
            names.insert(var.trim().to_owned(), rest.trim_end_matches("\";").to_owned());
        }
        if let Some((var, rest)) = line.split_once("->Filename = L\"../../Textures/") {
            let key = names.get(var.trim()).cloned().unwrap_or_else(|| var.trim().to_owned());
            files.push((key, rest.trim_end_matches("\";").trim_end_matches(".dds").to_owned()));
        }
    }
    Some(files)
}

/// What the command lines write: file (without `.dds`) -> (format, mips, images assembled and their kind).
#[derive(Clone, Debug, Default)]
pub struct Written {
    pub format: String,
    pub mips: Option<u32>,
    pub assembled: Option<(String, usize)>,
}

pub fn commands(listing: &Listing) -> BTreeMap<String, Written> {
    let mut assembled: BTreeMap<String, (String, usize)> = BTreeMap::new();
    let mut written = BTreeMap::new();
    for line in listing.text().lines().filter(|l| !l.starts_with("rem")) {
        let words: Vec<&str> = line.split_whitespace().collect();
        let flag = |name: &str| words.iter().position(|w| *w == name).and_then(|i| words.get(i + 1)).copied();
        let stem = |file: &str| {
            file.rsplit(['/', '\\']).next().unwrap_or(file).rsplit_once('.').map_or(file, |(s, _)| s).to_owned()
        };
        match words.first() {
            Some(&"texassemble") => {
                let Some(out) = flag("-o") else { continue };
                let mut inputs = 0;
                let mut skip = false;
                for w in &words[2..] {
                    if skip {
                        skip = false;
                    } else if w.starts_with('-') {
                        skip = true;
                    } else {
                        inputs += 1;
                    }
                }
                assembled.insert(stem(out), (words.get(1).copied().unwrap_or("").to_owned(), inputs));
            }
            Some(&"texconv") => {
                // -o is a folder; the output keeps the input's base name (with -px / -sx around it).
                let (Some(folder), Some(input)) = (flag("-o"), words.last()) else { continue };
                let name = format!("{}{}{}", flag("-px").unwrap_or(""), stem(input), flag("-sx").unwrap_or(""));
                let mips = flag("-m").and_then(|m| m.parse().ok());
                let from = assembled.get(&stem(input)).cloned();
                written.insert(
                    format!("{folder}/{name}"),
                    Written { format: flag("-f").unwrap_or("").to_owned(), mips, assembled: from },
                );
            }
            _ => {}
        }
    }
    written
}

/// The images the view needs assembled: (texassemble's kind, count).
fn images_needed(dimension: SrvDimension) -> Option<(&'static str, usize)> {
    match dimension {
        SrvDimension::TextureCube => Some(("cube", 6)),
        SrvDimension::TextureCubeArray { cubes } => Some(("cubearray", 6 * cubes as usize)),
        SrvDimension::Texture2DArray { array_size } => Some(("array", array_size as usize)),
        SrvDimension::Texture3D { depth } => Some(("volume", depth as usize)),
        SrvDimension::Texture1D | SrvDimension::Texture2D => None,
    }
}

/// A resource as the program creates it: its format and mip count where known.
#[derive(Clone, Debug)]
struct Resource {
    file: String,
    format: Option<String>,
    mips: Option<u32>,
}

fn resources(
    demo: Demo,
    loaded: &[(String, String)],
    written: &BTreeMap<String, Written>,
    facts: &CodeFacts,
) -> BTreeMap<String, Resource> {
    let shown = facts.first_pass.as_ref().unwrap_or(&facts.texture);
    let full = texel_core::mip::full_mip_count(shown.width, shown.height);
    let _ = demo;
    loaded
        .iter()
        .map(|(key, file)| {
            let resource = match written.get(&format!("Textures/{file}")) {
                Some(w) => Resource {
                    file: file.clone(),
                    format: Some(w.format.clone()),
                    mips: w.mips.map(|m| if m == 0 { full } else { m }),
                },
                None => match book::book_file(file) {
                    Some(b) => Resource { file: file.clone(), format: b.format.map(str::to_owned), mips: b.mips },
                    None => Resource { file: file.clone(), format: None, mips: None },
                },
            };
            (key.clone(), resource)
        })
        .collect()
}

/// Every file LoadTextures loads is the book's or the texconv step's, with the images its view needs.
fn check_files(
    program: &[Function],
    command: &BTreeMap<String, Written>,
    facts: &CodeFacts,
    problems: &mut Vec<String>,
) {
    let Some(loaded) = loads(program) else { return };
    for (key, file) in &loaded {
        let by_texconv = command.contains_key(&format!("Textures/{file}"));
        if !by_texconv && book::book_file(file).is_none() {
            let wrote: Vec<&String> = command.keys().collect();
            problems.push(format!(
                "LoadTextures loads {file}.dds ({key}), which the book does not ship and the texconv step does not write (it writes {wrote:?})"
            ));
        }
    }
    let shown = facts.first_pass.as_ref().unwrap_or(&facts.texture);
    for (path, w) in command {
        let file = path.trim_start_matches("Textures/");
        if !path.starts_with("Textures/") {
            problems.push(format!("texconv writes {path}, outside the Textures folder the book loads from"));
        }
        if !loaded.iter().any(|(_, f)| f == file) {
            problems.push(format!("the texconv step writes Textures\\{file}.dds, which LoadTextures never loads"));
        }
        match (images_needed(shown.dimension), &w.assembled) {
            (Some((kind, count)), Some((made, images))) => {
                if kind != made || count != *images {
                    problems.push(format!(
                        "{file}.dds is assembled as a {made} of {images} images; its SRV ({:?}) needs a {kind} of {count}",
                        shown.dimension
                    ));
                }
            }
            (Some((kind, count)), None) => {
                problems.push(format!("{file}.dds needs texassemble {kind} of {count} images; none is shown"))
            }
            (None, Some((made, _))) => problems.push(format!("{file}.dds is assembled as a {made}, but its SRV is 2D")),
            (None, None) => {}
        }
    }
}

/// Every SRV's format and mip range fits the resource it views.
fn check_views(f: &Function, resources: &BTreeMap<String, Resource>, context: &str, problems: &mut Vec<String>) {
    let mut vars: BTreeMap<String, String> = BTreeMap::new();
    let mut vector: Vec<String> = Vec::new();
    let (mut format, mut mips, mut first) = (String::new(), String::new(), 0i64);
    for line in code_lines(&f.code) {
        if let Some((left, right)) = line.split_once(" = mTextures[\"")
            && let Some(var) = left.strip_prefix("auto ")
        {
            vars.insert(var.trim().to_owned(), right.split('"').next().unwrap_or("").to_owned());
        }
        if let Some(key) = line.strip_prefix("mTextures[\"").and_then(|r| r.split('"').next()) {
            vector.push(key.to_owned());
        }
        if let Some(v) = line.strip_prefix("srvDesc.Format = ") {
            format = v.trim_end_matches(';').to_owned();
        }
        if let Some((_, v)) = line.split_once(".MipLevels = ").filter(|_| line.starts_with("srvDesc.")) {
            mips = v.trim_end_matches(';').to_owned();
        }
        if let Some((_, v)) = line.split_once(".MostDetailedMip = ").filter(|_| line.starts_with("srvDesc.")) {
            first = v.trim_end_matches(';').parse().unwrap_or(0);
        }
        let Some(args) = line.split("CreateShaderResourceView(").nth(1) else { continue };
        let viewed = args.split(['.', ',']).next().unwrap_or("").trim();
        let keys: Vec<String> = if viewed.starts_with("tex2DList[") {
            vector.clone()
        } else {
            vars.get(viewed).cloned().into_iter().collect()
        };
        for key in keys {
            let Some(resource) = resources.get(&key) else { continue };
            let from_resource = format.contains("->GetDesc().Format");
            if from_resource {
                let of = format.split("->GetDesc()").next().unwrap_or("");
                if of != viewed && !(viewed.starts_with("tex2DList[") && of.starts_with("tex2DList[")) {
                    problems.push(format!("{context}: the SRV of {viewed} takes its format from {of}"));
                }
            } else {
                let literal = format.trim_start_matches("DXGI_FORMAT_");
                match &resource.format {
                    Some(real) if real == literal => {}
                    Some(real) => problems.push(format!(
                        "{context}: the SRV of {key} is {literal}, but {}.dds is {real}: an invalid view",
                        resource.file
                    )),
                    None => problems.push(format!(
                        "{context}: the SRV of {key} names {literal}, but the format of the book's {}.dds is the file's own: take it from the resource (GetDesc().Format)",
                        resource.file
                    )),
                }
            }
            if !mips.contains("->GetDesc().MipLevels") && mips != "-1" {
                let levels: i64 = mips.parse().unwrap_or(0);
                match resource.mips {
                    Some(real) if first + levels <= i64::from(real) && levels > 0 => {}
                    Some(real) => problems.push(format!(
                        "{context}: the SRV of {key} views levels {first}..{} of {}.dds, which has {real}",
                        first + levels,
                        resource.file
                    )),
                    None => problems.push(format!(
                        "{context}: the SRV of {key} names {levels} mip levels, but the book's {}.dds has its own count: take it from the resource",
                        resource.file
                    )),
                }
            } else if let Some(real) = resource.mips
                && first >= i64::from(real)
            {
                problems.push(format!(
                    "{context}: MostDetailedMip {first} of {}.dds, which has {real} levels",
                    resource.file
                ));
            }
        }
    }
}

/// One HLSL item a listing declares: name, register (class, first, count, space).
fn hlsl_items(code: &str) -> Vec<(String, Option<(char, u32, u32, u32)>)> {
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

fn register(text: &str) -> Option<(char, u32, u32, u32)> {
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
fn check_hlsl(demo: Demo, listing: &Listing, table: u32, problems: &mut Vec<String>) {
    let book_items = book::shader_items(demo);
    let files = book::shader_files(demo);
    let mut declared: Vec<(String, &str, Option<(char, u32, u32, u32)>)> = Vec::new();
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

/// The materials after the listing's BuildMaterials lines: the book's with
/// the listing's assignments, a material the listing makes in place of the
/// book's of that name or beside them.
fn check_materials(
    demo: Demo,
    program: &[Function],
    srv_written: Option<&[i64]>,
    srv_size: Option<i64>,
    problems: &mut Vec<String>,
) {
    let Some(f) = program.iter().find(|f| f.name == "BuildMaterials") else { return };
    let book = book::materials(demo);
    let mut made: Vec<String> = Vec::new();
    let mut fields: BTreeMap<String, BTreeMap<String, i64>> = BTreeMap::new();
    for line in code_lines(&f.code) {
        if let Some((left, _)) = line.split_once(" = std::make_unique<Material>()") {
            made.push(left.trim_start_matches("auto ").trim().to_owned());
        }
        for field in ["MatCBIndex", "DiffuseSrvHeapIndex", "NormalSrvHeapIndex"] {
            if let Some((name, value)) = line.split_once(&format!("->{field} = ")) {
                if let Ok(v) = value.trim_end_matches(';').parse() {
                    fields.entry(name.trim().to_owned()).or_default().insert(field.to_owned(), v);
                }
            }
        }
    }
    // A material the listing makes under a book name takes the place of the book's lines for it.
    let mut all: BTreeMap<String, BTreeMap<String, i64>> = BTreeMap::new();
    {
        for (name, cb, diffuse, normal) in book {
            let entry = all.entry((*name).to_owned()).or_default();
            entry.insert("MatCBIndex".to_owned(), i64::from(*cb));
            entry.insert("DiffuseSrvHeapIndex".to_owned(), i64::from(*diffuse));
            if let Some(n) = normal {
                entry.insert("NormalSrvHeapIndex".to_owned(), i64::from(*n));
            }
        }
    }
    for (name, values) in &fields {
        if !made.contains(name) && !all.contains_key(name) {
            problems.push(format!("BuildMaterials sets {name}, which is no material of the book's or the listing's"));
            continue;
        }
        all.entry(name.clone()).or_default().extend(values.clone());
    }
    for name in &made {
        all.entry(name.clone()).or_default();
    }
    for used in book::materials_used(demo) {
        if !all.contains_key(*used) {
            problems.push(format!(
                "the book's BuildRenderItems uses mMaterials[\"{used}\"], which the listing's BuildMaterials no longer makes"
            ));
        }
    }
    let count = all.len() as i64;
    let mut seen: BTreeMap<i64, String> = BTreeMap::new();
    for (name, values) in &all {
        match values.get("MatCBIndex") {
            Some(cb) => {
                if *cb < 0 || *cb >= count {
                    problems.push(format!(
                        "{name}'s MatCBIndex {cb} is outside the material buffer of mMaterials.size() = {count}"
                    ));
                }
                if let Some(other) = seen.insert(*cb, name.clone()) {
                    problems.push(format!("{name} and {other} share MatCBIndex {cb}"));
                }
            }
            None => problems.push(format!("{name} gets no MatCBIndex")),
        }
        for field in ["DiffuseSrvHeapIndex", "NormalSrvHeapIndex"] {
            let Some(slot) = values.get(field) else { continue };
            if let Some(size) = srv_size
                && (*slot < 0 || *slot >= size)
            {
                problems.push(format!("{name}'s {field} {slot} is outside the SRV heap of {size}"));
            }
            // The sky's material is drawn by Sky.hlsl, which reads only gCubeMap.
            if name != "sky"
                && let Some(written) = srv_written
                && !written.contains(slot)
            {
                problems.push(format!("{name}'s {field} is slot {slot}, which BuildDescriptorHeaps never writes"));
            }
        }
    }
}

/// Where a listing fills ObjectConstants, it fills every field the demo's shaders read.
fn check_object_constants(demo: Demo, listing: &Listing, problems: &mut Vec<String>) {
    for f in functions(listing) {
        if !f.code.contains("ObjectConstants objConstants;") {
            continue;
        }
        for field in book::object_constants(demo) {
            if !f.code.contains(&format!("objConstants.{field} ="))
                && !f.code.contains(&format!("&objConstants.{field},"))
            {
                problems
                    .push(format!("{} fills ObjectConstants without {field}, which the {demo:?} shaders read", f.name));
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
    for listing in std::iter::once(program).chain(others.iter().copied()) {
        if listing.language == Language::Cpp {
            check_object_constants(demo, listing, &mut problems);
            // A panel's lines (the texture transforms') in their functions, in the book's order too.
            let members: Vec<String> = declared.clone();
            check_order(demo, &functions(listing), &members, &mut problems);
        }
    }
    problems.sort();
    problems.dedup();
    problems
}
