//! What a compiler does not catch in the code path, checked on the text a
//! student sees: no shader register declared twice or bound twice (a
//! static sampler and a table), every register the HLSL declares bound by
//! the root signature, every root parameter index used declared and of the
//! kind used, every heap index inside the heap, the SRV's dimension that of
//! the texture, and the sampler the code builds sampling as the state does.

mod sampler;

use super::{CodeFacts, CodeStep, Language};
use crate::d3d12_sampler::{SamplerDesc, StaticSamplerPreset};
use sampler::check_sampler;

/// Every problem found in `steps` (the code path of `facts` with `sampler`), in words.
pub fn check(steps: &[CodeStep], facts: &CodeFacts, sampler: &SamplerDesc) -> Vec<String> {
    let mut problems = Vec::new();
    let text_of = |id: &str, language: Language| -> String {
        steps
            .iter()
            .filter(|s| s.id == id && s.d3d12.language == language)
            .map(|s| s.d3d12.text())
            .collect::<Vec<_>>()
            .join("\n")
    };
    let hlsl = text_of("shader", Language::Hlsl);
    let root = text_of("root-signature", Language::Cpp);
    let heap = text_of("srv", Language::Cpp);
    let draw = text_of("draw", Language::Cpp);
    let materials = text_of("materials", Language::Cpp);
    if hlsl.is_empty() || root.is_empty() || heap.is_empty() || draw.is_empty() {
        problems.push("a step is missing: shader, root-signature, srv and draw are all needed".to_owned());
        return problems;
    }
    let declarations = hlsl_registers(&hlsl, &mut problems);
    let signature = RootSignature::parse(&root, &mut problems);
    check_registers(facts.demo, &declarations, &signature, &mut problems);
    check_parameters(&signature, &draw, &mut problems);
    check_heap(&heap, &draw, &materials, &signature, &mut problems);
    check_dimension(steps, facts, &heap, &hlsl, &mut problems);
    check_sampler(facts.demo, &root, &heap, &hlsl, &declarations, sampler, &mut problems);
    problems
}

/// Code without `//` comments, line by line.
pub(super) fn code_lines(text: &str) -> impl Iterator<Item = &str> {
    text.lines().map(|line| line.split("//").next().unwrap_or("").trim()).filter(|line| !line.is_empty())
}

/// One `name : register(x, spaceN)` declaration.
#[derive(Clone, Debug, PartialEq)]
pub struct Declaration {
    pub kind: String,
    pub name: String,
    /// `t`, `s`, `b` or `u`.
    pub class: char,
    pub first: u32,
    pub count: u32,
    pub space: u32,
}

fn hlsl_registers(hlsl: &str, problems: &mut Vec<String>) -> Vec<Declaration> {
    let mut found: Vec<Declaration> = Vec::new();
    for line in code_lines(hlsl) {
        let Some((left, right)) = line.split_once(": register(") else { continue };
        let inside = right.split(')').next().unwrap_or("");
        let mut words = left.split_whitespace();
        let (Some(kind), Some(name)) = (words.next(), words.next()) else { continue };
        let (name, count) = match name.split_once('[') {
            Some((base, rest)) => (base, rest.trim_end_matches(']').parse().unwrap_or(1)),
            None => (name, 1),
        };
        let mut parts = inside.split(',').map(str::trim);
        let register = parts.next().unwrap_or("");
        let space = parts.next().and_then(|s| s.strip_prefix("space")).and_then(|s| s.parse().ok()).unwrap_or(0);
        let mut chars = register.chars();
        let Some(class) = chars.next() else { continue };
        let Ok(first) = chars.as_str().parse::<u32>() else { continue };
        let declaration = Declaration { kind: kind.to_owned(), name: name.to_owned(), class, first, count, space };
        for other in &found {
            if other.name == declaration.name {
                problems.push(format!("HLSL declares {} twice", declaration.name));
            } else if other.class == class
                && other.space == space
                && other.first < first + count
                && first < other.first + other.count
            {
                problems.push(format!(
                    "HLSL registers overlap: {} and {} both use {class}{first} (space{space})",
                    other.name, declaration.name
                ));
            }
        }
        found.push(declaration);
    }
    found
}

/// A root parameter as initialised.
#[derive(Clone, Debug, PartialEq)]
enum Parameter {
    /// A descriptor table of ranges: (type SRV/SAMPLER/CBV/UAV, count, base register, space).
    Table(Vec<(String, u32, u32, u32)>),
    Cbv(u32),
    Srv(u32, u32),
}

#[derive(Debug, Default)]
struct RootSignature {
    parameters: Vec<Option<Parameter>>,
    /// (register, variable name) of the static samplers passed.
    static_samplers: Vec<(u32, String)>,
}

/// The numbers in `args` (`1, 0` of `Init(D3D12_DESCRIPTOR_RANGE_TYPE_SRV, 1, 0)`).
fn numbers(args: &str) -> Vec<u32> {
    args.split(',').filter_map(|a| a.trim().trim_end_matches([')', ';']).parse().ok()).collect()
}

fn call_args<'a>(line: &'a str, call: &str) -> Option<&'a str> {
    let start = line.find(call)? + call.len();
    let rest = &line[start..];
    Some(rest.rsplit_once(')').map_or(rest, |(inside, _)| inside))
}

impl RootSignature {
    fn parse(root: &str, problems: &mut Vec<String>) -> RootSignature {
        let mut ranges: Vec<(String, (String, u32, u32, u32))> = Vec::new();
        let mut signature = RootSignature::default();
        let mut declared = None;
        for line in code_lines(root) {
            if let Some((var, args)) = line.split_once(".Init(D3D12_DESCRIPTOR_RANGE_TYPE_") {
                let (kind, rest) = args.split_once(',').unwrap_or((args, ""));
                let n = numbers(rest);
                ranges.push((
                    var.trim().to_owned(),
                    (
                        kind.to_owned(),
                        n.first().copied().unwrap_or(0),
                        n.get(1).copied().unwrap_or(0),
                        n.get(2).copied().unwrap_or(0),
                    ),
                ));
            }
            if let Some(rest) = line.strip_prefix("CD3DX12_ROOT_PARAMETER slotRootParameter[") {
                declared = rest.split(']').next().and_then(|n| n.parse::<usize>().ok());
                signature.parameters = vec![None; declared.unwrap_or(0)];
            }
            if let Some(rest) = line.strip_prefix("slotRootParameter[") {
                let Some((index, call)) = rest.split_once("].") else { continue };
                let Ok(index) = index.parse::<usize>() else { continue };
                let parameter = if let Some(args) = call_args(call, "InitAsDescriptorTable(") {
                    let table: Vec<_> = args
                        .split(',')
                        .filter_map(|a| a.trim().strip_prefix('&'))
                        .filter_map(|name| ranges.iter().find(|(v, _)| v == name).map(|(_, r)| r.clone()))
                        .collect();
                    Parameter::Table(table)
                } else if let Some(args) = call_args(call, "InitAsConstantBufferView(") {
                    Parameter::Cbv(numbers(args).first().copied().unwrap_or(0))
                } else if let Some(args) = call_args(call, "InitAsShaderResourceView(") {
                    let n = numbers(args);
                    Parameter::Srv(n.first().copied().unwrap_or(0), n.get(1).copied().unwrap_or(0))
                } else {
                    continue;
                };
                match signature.parameters.get_mut(index) {
                    Some(slot @ None) => *slot = Some(parameter),
                    Some(Some(_)) => problems.push(format!("slotRootParameter[{index}] is initialised twice")),
                    None => problems.push(format!(
                        "slotRootParameter[{index}] is outside the array of {}",
                        signature.parameters.len()
                    )),
                }
            }
            if let Some(rest) = line.strip_prefix("CD3DX12_ROOT_SIGNATURE_DESC rootSigDesc(") {
                let count = rest.split(',').next().and_then(|n| n.trim().parse::<usize>().ok());
                if count != declared {
                    problems.push(format!(
                        "rootSigDesc is given {count:?} root parameters, but slotRootParameter has {declared:?}"
                    ));
                }
            }
        }
        for (index, parameter) in signature.parameters.iter().enumerate() {
            if parameter.is_none() {
                problems.push(format!("slotRootParameter[{index}] is never initialised"));
            }
        }
        // Static samplers: `const CD3DX12_STATIC_SAMPLER_DESC name(` with the register on the next code line.
        let lines: Vec<&str> = code_lines(root).collect();
        for (i, line) in lines.iter().enumerate() {
            if let Some(rest) = line.strip_prefix("const CD3DX12_STATIC_SAMPLER_DESC ") {
                let name = rest.split('(').next().unwrap_or("").trim().to_owned();
                let register = lines.get(i + 1).and_then(|l| l.trim_end_matches(',').parse::<u32>().ok());
                match register {
                    Some(register) => signature.static_samplers.push((register, name)),
                    None => problems.push(format!("the static sampler {name} has no register")),
                }
            }
        }
        let seventh_passed = root.contains("samplers[6] = custom;");
        if signature.static_samplers.iter().any(|(_, name)| name == "custom") && !seventh_passed {
            problems.push("the seventh static sampler is declared but not passed to the root signature".to_owned());
        }
        for (register, name) in &signature.static_samplers {
            if signature.static_samplers.iter().filter(|(r, _)| r == register).count() > 1 {
                problems.push(format!("two static samplers use s{register} ({name})"));
            }
        }
        signature
    }

    /// The ranges of every table, with their parameter index.
    fn ranges(&self) -> impl Iterator<Item = (usize, &(String, u32, u32, u32))> {
        self.parameters.iter().enumerate().flat_map(|(index, p)| match p {
            Some(Parameter::Table(ranges)) => ranges.iter().map(move |r| (index, r)).collect::<Vec<_>>(),
            _ => Vec::new(),
        })
    }
}

fn check_registers(
    demo: super::Demo,
    declarations: &[Declaration],
    signature: &RootSignature,
    problems: &mut Vec<String>,
) {
    for d in declarations {
        for register in d.first..d.first + d.count {
            let bound: Vec<String> = match d.class {
                's' => {
                    let mut by = Vec::new();
                    for (r, name) in &signature.static_samplers {
                        if *r == register && d.space == 0 {
                            by.push(format!("the static sampler {name}"));
                            let book = StaticSamplerPreset::all().into_iter().find(|p| p.name == name);
                            if let Some(book) = book
                                && super::sampler::hlsl_name(demo, crate::d3d12_sampler::SamplerBinding::Book(book))
                                    != d.name
                            {
                                problems.push(format!(
                                    "HLSL declares {} at s{register}, where the root signature has the static sampler {name}",
                                    d.name
                                ));
                            }
                        }
                    }
                    for (index, (kind, count, base, space)) in signature.ranges() {
                        if kind == "SAMPLER" && *space == d.space && (*base..base + count).contains(&register) {
                            by.push(format!("the sampler table (root parameter {index})"));
                        }
                    }
                    by
                }
                't' => {
                    let mut by = Vec::new();
                    for (index, (kind, count, base, space)) in signature.ranges() {
                        if kind == "SRV" && *space == d.space && (*base..base + count).contains(&register) {
                            by.push(format!("root parameter {index}'s table"));
                        }
                    }
                    for (index, p) in signature.parameters.iter().enumerate() {
                        if let Some(Parameter::Srv(r, space)) = p
                            && *r == register
                            && *space == d.space
                        {
                            by.push(format!("root parameter {index}'s SRV"));
                        }
                    }
                    by
                }
                _ => vec!["(not checked)".to_owned()],
            };
            match bound.len() {
                0 => problems.push(format!(
                    "HLSL's {} uses {}{register} (space{}), which the root signature does not bind",
                    d.name, d.class, d.space
                )),
                1 => {}
                _ => problems.push(format!("{}{register} is bound twice: {}", d.class, bound.join(" and "))),
            }
        }
    }
}

fn check_parameters(signature: &RootSignature, draw: &str, problems: &mut Vec<String>) {
    let calls = [
        ("SetGraphicsRootDescriptorTable(", "a descriptor table"),
        ("SetGraphicsRootConstantBufferView(", "a CBV"),
        ("SetGraphicsRootShaderResourceView(", "an SRV"),
    ];
    let mut bound_sampler_table = false;
    for line in code_lines(draw) {
        for (call, kind) in calls {
            let Some(args) = call_args(line, call) else { continue };
            let Some(index) = args.split(',').next().and_then(|i| i.trim().parse::<usize>().ok()) else { continue };
            match signature.parameters.get(index).cloned().flatten() {
                None => problems.push(format!(
                    "{call}{index}, ...) uses root parameter {index}; the root signature has {}",
                    signature.parameters.len()
                )),
                Some(parameter) => {
                    let fits = matches!(
                        (&parameter, kind),
                        (Parameter::Table(_), "a descriptor table")
                            | (Parameter::Cbv(_), "a CBV")
                            | (Parameter::Srv(..), "an SRV")
                    );
                    if !fits {
                        problems
                            .push(format!("root parameter {index} is bound as {kind} but declared as {parameter:?}"));
                    }
                    if let Parameter::Table(ranges) = &parameter {
                        let sampler_table = ranges.iter().any(|(k, ..)| k == "SAMPLER");
                        let from_sampler_heap = args.contains("mSamplerHeap");
                        if sampler_table != from_sampler_heap {
                            problems.push(format!(
                                "root parameter {index} is a {} table but is bound from {}",
                                if sampler_table { "sampler" } else { "CBV/SRV/UAV" },
                                if from_sampler_heap { "the sampler heap" } else { "the SRV heap" }
                            ));
                        }
                        bound_sampler_table |= sampler_table;
                    }
                }
            }
        }
    }
    let has_sampler_table = signature.ranges().any(|(_, (k, ..))| k == "SAMPLER");
    if has_sampler_table {
        if !bound_sampler_table {
            problems.push("the root signature has a sampler table the draw never binds".to_owned());
        }
        let heaps = code_lines(draw).find(|l| l.starts_with("ID3D12DescriptorHeap* descriptorHeaps[]")).unwrap_or("");
        if !heaps.contains("mSamplerHeap") {
            problems.push("SetDescriptorHeaps does not set the sampler heap".to_owned());
        }
    }
}

/// `k` of `name = k` in `line` (code or a comment).
fn assigned_number(line: &str, name: &str) -> Option<u32> {
    let rest = &line[line.find(name)? + name.len()..];
    let value = rest.trim_start().strip_prefix('=')?.trim_start();
    let digits: String = value.chars().take_while(char::is_ascii_digit).collect();
    digits.parse().ok()
}

fn check_heap(heap: &str, draw: &str, materials: &str, signature: &RootSignature, problems: &mut Vec<String>) {
    let Some(size) = code_lines(heap)
        .find_map(|l| l.strip_prefix("srvHeapDesc.NumDescriptors"))
        .and_then(|rest| rest.trim_start().strip_prefix('=')?.trim().trim_end_matches(';').parse::<u32>().ok())
    else {
        problems.push("the SRV heap's NumDescriptors is not a number".to_owned());
        return;
    };
    let mut check = |what: String, index: u32| {
        if index >= size {
            problems.push(format!("{what} is slot {index}, outside the SRV heap of {size}"));
        }
    };
    for line in code_lines(heap) {
        if let Some(args) = call_args(line, "hDescriptor.Offset(")
            && let Some(k) = numbers(args).first()
        {
            check("hDescriptor.Offset".to_owned(), *k);
        }
    }
    // Comments name each material's slot in chapter 9 (`DiffuseSrvHeapIndex = 2`).
    for line in heap.lines().chain(draw.lines()).chain(materials.lines()) {
        for name in ["DiffuseSrvHeapIndex", "NormalSrvHeapIndex"] {
            if let Some(k) = assigned_number(line, name) {
                check(name.to_owned(), k);
            }
        }
    }
    // A table bound at the heap's start covers its ranges' descriptors from slot 0.
    for line in code_lines(draw) {
        let Some(args) = call_args(line, "SetGraphicsRootDescriptorTable(") else { continue };
        if !args.contains("mSrvDescriptorHeap->GetGPUDescriptorHandleForHeapStart()") {
            continue;
        }
        let index = args.split(',').next().and_then(|i| i.trim().parse::<usize>().ok());
        if let Some(Some(Parameter::Table(ranges))) = index.and_then(|i| signature.parameters.get(i)) {
            let descriptors: u32 = ranges.iter().map(|(_, count, ..)| count).sum();
            if descriptors > size {
                problems.push(format!(
                    "the table at the heap's start needs {descriptors} descriptors; the heap has {size}"
                ));
            }
        }
    }
    let srvs = code_lines(heap).filter(|l| l.contains("CreateShaderResourceView(")).count() as u32;
    if srvs > size {
        problems.push(format!("{srvs} SRVs are written into a heap of {size}"));
    }
}

fn check_dimension(steps: &[CodeStep], facts: &CodeFacts, heap: &str, hlsl: &str, problems: &mut Vec<String>) {
    let t = &facts.texture;
    if facts.normal_map.is_none() {
        let expected = format!("srvDesc.ViewDimension = {};", t.dimension.d3d12_name());
        if !code_lines(heap).any(|l| l == expected) {
            problems.push(format!("the SRV is not {} ({expected} missing)", t.dimension.d3d12_name()));
        }
        let member = t.dimension.union_member();
        for line in code_lines(heap) {
            if let Some(rest) = line.strip_prefix("srvDesc.")
                && let Some((field, _)) = rest.split_once('.')
                && field.chars().all(|c| c.is_ascii_alphanumeric())
                && field != member
            {
                problems.push(format!("the SRV sets srvDesc.{field}, but its dimension is {member}"));
            }
        }
        let declared = format!("{} gDiffuseMap", t.dimension.hlsl_type());
        if !code_lines(hlsl).any(|l| l.split_whitespace().collect::<Vec<_>>().join(" ").starts_with(&declared)) {
            problems.push(format!("HLSL does not declare {declared}"));
        }
    } else {
        if !code_lines(heap).any(|l| l == "srvDesc.ViewDimension = D3D12_SRV_DIMENSION_TEXTURECUBE;") {
            problems.push("the sky's SRV is not TEXTURECUBE".to_owned());
        }
        // gCubeMap (t0) is Common.hlsl's: no listing declares it again.
        if hlsl.contains(" gCubeMap : register(") {
            problems.push("HLSL declares Common.hlsl's gCubeMap again".to_owned());
        }
    }
    let view = format!("dimension: Some(wgpu::TextureViewDimension::{}),", t.dimension.wgpu_view());
    let load = steps.iter().find(|s| s.id == "load").map(|s| s.wgpu.as_str()).unwrap_or("");
    if !load.contains(&view) {
        problems.push(format!("the wgpu view is not {}", t.dimension.wgpu_view()));
    }
}
