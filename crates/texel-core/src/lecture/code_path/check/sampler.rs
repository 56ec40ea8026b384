//! The sampler the code builds, read back from its text (a book preset, the
//! seventh static sampler's arguments or the heap sampler's fields) and
//! compared with the state's, and its HLSL declaration and call.

use super::{Declaration, code_lines};
use crate::d3d12_sampler::{
    AddressMode, ComparisonFunc, Filter, SamplerBinding, SamplerDesc, StaticBorderColor, StaticSamplerPreset,
};

fn parse_float(text: &str) -> Option<f32> {
    let text = text.trim();
    match text {
        "D3D12_FLOAT32_MAX" => Some(f32::MAX),
        "-D3D12_FLOAT32_MAX" => Some(-f32::MAX),
        _ => text.trim_end_matches('f').parse().ok(),
    }
}

/// The arguments of `const CD3DX12_STATIC_SAMPLER_DESC name(...)`, comments removed.
fn static_args(text: &str, name: &str) -> Option<Vec<String>> {
    let code: String = code_lines(text).collect::<Vec<_>>().join(" ");
    let pattern = format!("CD3DX12_STATIC_SAMPLER_DESC {name}(");
    let start = code.find(&pattern)? + pattern.len();
    let inside = code[start..].split(");").next()?;
    Some(inside.split(',').map(|a| a.trim().to_owned()).collect())
}

/// The sampler the code builds: a book preset, the seventh static sampler or the heap's desc.
fn sampler_shown(root: &str, heap: &str) -> Result<(SamplerBinding, SamplerDesc), String> {
    let address = |name: &str| AddressMode::ALL.into_iter().find(|m| m.d3d12_name() == name);
    if let Some(args) = static_args(root, "custom") {
        let get = |i: usize| args.get(i).map(String::as_str).unwrap_or("");
        let border = StaticBorderColor::ALL.into_iter().find(|b| b.d3d12_name() == get(8));
        let parsed = (|| {
            Some(SamplerDesc {
                filter: Filter::from_d3d12_name(get(1)).ok()?,
                address_u: address(get(2))?,
                address_v: address(get(3))?,
                address_w: address(get(4))?,
                mip_lod_bias: parse_float(get(5))?,
                max_anisotropy: get(6).parse().ok()?,
                comparison_func: get(7).parse::<ComparisonFunc>().ok()?,
                border_color: border?.float_value()?,
                min_lod: parse_float(get(9))?,
                max_lod: parse_float(get(10))?,
            })
        })();
        let register = get(0);
        if register != "6" {
            return Err(format!("the seventh static sampler is at s{register}, not s6"));
        }
        return parsed
            .map(|d| (SamplerBinding::SeventhStatic { border: border.unwrap_or(StaticBorderColor::OpaqueWhite) }, d))
            .ok_or_else(|| format!("the seventh static sampler's arguments do not parse: {args:?}"));
    }
    if heap.contains("D3D12_SAMPLER_DESC samplerDesc") {
        let field = |name: &str| {
            code_lines(heap)
                .find_map(|l| l.strip_prefix(&format!("samplerDesc.{name} = ")))
                .map(|v| v.trim_end_matches(';').to_owned())
                .unwrap_or_default()
        };
        let parsed = (|| {
            Some(SamplerDesc {
                filter: Filter::from_d3d12_name(&field("Filter")).ok()?,
                address_u: address(&field("AddressU"))?,
                address_v: address(&field("AddressV"))?,
                address_w: address(&field("AddressW"))?,
                mip_lod_bias: parse_float(&field("MipLODBias"))?,
                max_anisotropy: field("MaxAnisotropy").parse().ok()?,
                comparison_func: field("ComparisonFunc").parse::<ComparisonFunc>().ok()?,
                border_color: [
                    parse_float(&field("BorderColor[0]"))?,
                    parse_float(&field("BorderColor[1]"))?,
                    parse_float(&field("BorderColor[2]"))?,
                    parse_float(&field("BorderColor[3]"))?,
                ],
                min_lod: parse_float(&field("MinLOD"))?,
                max_lod: parse_float(&field("MaxLOD"))?,
            })
        })();
        return parsed
            .map(|d| (SamplerBinding::Heap, d))
            .ok_or_else(|| "the heap sampler's fields do not parse".to_owned());
    }
    let marked =
        root.lines().position(|l| l.contains("<- the sampler on screen")).ok_or("no sampler is marked as on screen")?;
    let lines: Vec<&str> = root.lines().collect();
    let start = lines[..=marked]
        .iter()
        .rposition(|l| l.contains("const CD3DX12_STATIC_SAMPLER_DESC "))
        .ok_or("no static sampler")?;
    let name =
        lines[start].split("CD3DX12_STATIC_SAMPLER_DESC ").nth(1).and_then(|r| r.split('(').next()).unwrap_or("");
    let preset =
        StaticSamplerPreset::all().into_iter().find(|p| p.name == name).ok_or(format!("{name} is none of the six"))?;
    // The six as written must be the book's.
    let args = static_args(root, name).unwrap_or_default();
    let filter = args.get(1).and_then(|f| Filter::from_d3d12_name(f).ok());
    if filter != Some(preset.desc.filter) || args.first().map(String::as_str) != Some(&preset.register.to_string()) {
        return Err(format!("{name} is not written as the book's: {args:?}"));
    }
    Ok((SamplerBinding::Book(preset), preset.desc))
}

pub(super) fn check_sampler(
    demo: crate::lecture::code_path::Demo,
    root: &str,
    heap: &str,
    hlsl: &str,
    declarations: &[Declaration],
    sampler: &SamplerDesc,
    problems: &mut Vec<String>,
) {
    let (accepted, out_of_range) = sampler.d3d12_accepts();
    for value in &out_of_range {
        let comment = value.comment();
        if !root.contains(&comment) && !heap.contains(&comment) {
            problems.push(format!("a value out of D3D12's range is neither clamped nor marked: {comment}"));
        }
    }
    match sampler_shown(root, heap) {
        Err(problem) => problems.push(problem),
        Ok((binding, shown)) => {
            if !shown.samples_like(&accepted) {
                problems.push(format!(
                    "the sampler the code builds ({binding:?}: {shown:?}) does not sample as the state's ({accepted:?})"
                ));
            }
            if binding != sampler.binding() {
                problems.push(format!("the code puts the sampler in {binding:?}; D3D12 needs {:?}", sampler.binding()));
            }
            let name = crate::lecture::code_path::sampler::hlsl_name(demo, binding);
            let register = binding.register();
            match declarations.iter().find(|d| d.name == name) {
                Some(d) if d.class == 's' && d.first == register => {
                    let wants = if sampler.compares().is_some() { "SamplerComparisonState" } else { "SamplerState" };
                    if d.kind != wants {
                        problems.push(format!("{name} is a {} but the filter needs a {wants}", d.kind));
                    }
                }
                Some(_) => problems.push(format!("HLSL declares {name} elsewhere than s{register}")),
                // One of the book's six: the demo's own shader file may declare it (the compile checks
                // against the book's files whether it does).
                None if matches!(binding, SamplerBinding::Book(_)) => {}
                None => problems.push(format!("HLSL does not declare {name} at s{register}")),
            }
            let call = if sampler.compares().is_some() { ".SampleCmp(" } else { ".Sample(" };
            if !hlsl.contains(&format!("{call}{name},")) {
                problems.push(format!("HLSL never samples with {name} through {call}"));
            }
        }
    }
}
