//! The sampler in D3D12 code: where it goes ([`SamplerBinding`]), its
//! `CD3DX12_STATIC_SAMPLER_DESC` or `D3D12_SAMPLER_DESC`, and its HLSL
//! declaration and sampling call (`SampleCmp` for a COMPARISON_ filter).

use super::{Demo, Listing, Placement, SrvDimension};
use crate::d3d12_sampler::{MAX_MAX_ANISOTROPY, OutOfRange, SamplerBinding, SamplerDesc, StaticSamplerPreset};
use crate::words::code_text::CodeText;
use crate::words::template::fill;
use std::fmt::Write as _;

/// `1.0f`, `-0.5f`, `D3D12_FLOAT32_MAX`, and never `NaNf` (NaN is written as 0).
pub fn cpp_float(value: f32) -> String {
    if value.is_nan() {
        "0.0f".to_owned()
    } else if value >= f32::MAX {
        "D3D12_FLOAT32_MAX".to_owned()
    } else if value <= -f32::MAX {
        "-D3D12_FLOAT32_MAX".to_owned()
    } else {
        format!("{value:?}f")
    }
}

/// The book's HLSL name of a static sampler: `gsamPointWrap` for s0 ... `gsamAnisotropicClamp`.
pub fn book_hlsl_name(preset: StaticSamplerPreset) -> String {
    let mut chars = preset.name.chars();
    let capitalised = chars.next().map(|c| c.to_ascii_uppercase().to_string() + chars.as_str()).unwrap_or_default();
    format!("gsam{capitalised}")
}

/// The HLSL name of the sampler on screen in `demo`'s shaders: the book's
/// names, except the Crate's, whose Default.hlsl calls s0 (pointWrap) `gsamLinear`.
pub fn hlsl_name(demo: Demo, binding: SamplerBinding) -> String {
    match binding {
        SamplerBinding::Book(preset) if demo == Demo::Crate && preset.register == 0 => "gsamLinear".to_owned(),
        SamplerBinding::Book(preset) => book_hlsl_name(preset),
        SamplerBinding::SeventhStatic { .. } | SamplerBinding::Heap => "gsamCustom".to_owned(),
    }
}

/// `SamplerState gsamAnisotropicWrap : register(s4);` (a `SamplerComparisonState` for COMPARISON_ filters).
pub fn hlsl_declaration(demo: Demo, desc: &SamplerDesc) -> String {
    let binding = desc.binding();
    let kind = if desc.compares().is_some() { "SamplerComparisonState" } else { "SamplerState" };
    let comment = match binding {
        SamplerBinding::Book(_) => "",
        SamplerBinding::SeventhStatic { .. } => " // the seventh static sampler",
        SamplerBinding::Heap => " // the sampler heap's sampler (the root signature's sampler table)",
    };
    format!("{kind} {} : register(s{});{comment}\n", hlsl_name(demo, binding), binding.register())
}

/// The texture coordinate HLSL passes for `dimension`: (u, v) for 2D, with
/// the slice on screen for arrays and volumes, a direction for cube maps.
fn coordinate(dimension: SrvDimension, shown_layer: u32) -> String {
    match dimension {
        SrvDimension::Texture1D => "pin.TexC.x".to_owned(),
        SrvDimension::Texture2D => "pin.TexC".to_owned(),
        SrvDimension::Texture2DArray { .. } => format!("float3(pin.TexC, {shown_layer}.0f)"),
        SrvDimension::TextureCube => "normalize(pin.NormalW)".to_owned(),
        SrvDimension::TextureCubeArray { .. } => format!("float4(normalize(pin.NormalW), {shown_layer}.0f)"),
        SrvDimension::Texture3D { depth } => {
            let w = (shown_layer as f32 + 0.5) / depth.max(1) as f32;
            format!("float3(pin.TexC, {w:?}f)")
        }
    }
}

/// The pixel shader's lines that read the diffuse map into `diffuseAlbedo`
/// (times the material's `albedo`): `Sample`, or `SampleCmp` for a
/// COMPARISON_ filter, with a comment where the coordinate is not plain (u, v).
pub fn sample_lines(
    demo: Demo,
    texture: &str,
    dimension: SrvDimension,
    shown_layer: u32,
    desc: &SamplerDesc,
    albedo: &str,
) -> String {
    let sampler = hlsl_name(demo, desc.binding());
    let coordinate = coordinate(dimension, shown_layer);
    let mut text = String::new();
    if matches!(dimension, SrvDimension::TextureCube | SrvDimension::TextureCubeArray { .. }) {
        text.push_str("// A cube map is read with a direction, not (u, v): here the surface normal.\n");
    }
    match (desc.compares(), dimension) {
        (Some(func), SrvDimension::Texture3D { .. }) => {
            let _ = writeln!(
                text,
                "// COMPARISON_ filters ({}) need SampleCmp, which Texture3D does not have.",
                func.d3d12_name()
            );
            let _ = writeln!(text, "float4 diffuseAlbedo = {albedo};");
        }
        (Some(func), _) => {
            let _ = writeln!(
                text,
                "// A COMPARISON_ filter works only through the comparing reads: SampleCmp (pixel shader only),\n\
                 // SampleCmpLevelZero (any stage, level 0) and GatherCmp. Every tap is compared with the\n\
                 // reference ({}: 1 where reference {} texel), and the 0/1 results are filtered.\n\
                 // D3D12 allows it only for formats that support comparison (R32_FLOAT, R16_UNORM,\n\
                 // R24_UNORM_X8_TYPELESS, ...): a depth or shadow map, not a colour texture.",
                func.d3d12_name(),
                comparison_symbol(func)
            );
            let _ = writeln!(text, "float reference = pin.PosH.z;");
            let _ = writeln!(text, "float lit = {texture}.SampleCmp({sampler}, {coordinate}, reference);");
            let _ = writeln!(text, "float4 diffuseAlbedo = lit * {albedo};");
        }
        (None, _) => {
            let _ = writeln!(text, "float4 diffuseAlbedo = {texture}.Sample({sampler}, {coordinate}) * {albedo};");
        }
    }
    text
}

fn comparison_symbol(func: crate::d3d12_sampler::ComparisonFunc) -> &'static str {
    use crate::d3d12_sampler::ComparisonFunc as F;
    match func {
        F::Never => "never",
        F::Less => "<",
        F::Equal => "==",
        F::LessEqual => "<=",
        F::Greater => ">",
        F::NotEqual => "!=",
        F::GreaterEqual => ">=",
        F::Always => "always",
    }
}

/// A book preset as GetStaticSamplers writes it (only the arguments it
/// gives), `indent` before each line, `mark` after the closing `);`.
pub fn book_preset_declaration(preset: StaticSamplerPreset, indent: &str, mark: &str) -> String {
    let d = preset.desc;
    let mut text = format!(
        "{indent}const CD3DX12_STATIC_SAMPLER_DESC {name}(\n{indent}    {reg}, // shaderRegister\n{indent}    {filter}, // filter\n{indent}    {u}, // addressU\n{indent}    {v}, // addressV\n{indent}    {w}",
        name = preset.name,
        reg = preset.register,
        filter = d.filter.d3d12_name(),
        u = d.address_u.d3d12_name(),
        v = d.address_v.d3d12_name(),
        w = d.address_w.d3d12_name(),
    );
    if d.max_anisotropy == MAX_MAX_ANISOTROPY {
        let _ = writeln!(text, "); // addressW{mark}");
    } else {
        let _ = writeln!(
            text,
            ", // addressW\n{indent}    {}, // mipLODBias\n{indent}    {}); // maxAnisotropy{mark}",
            cpp_float(d.mip_lod_bias),
            d.max_anisotropy
        );
    }
    text
}

/// The out-of-range notes of `desc`, as comment lines.
fn range_comments(out: &[OutOfRange], indent: &str) -> String {
    out.iter().map(|o| format!("{indent}{}\n", o.comment())).collect()
}

/// A seventh static sampler at s6 holding `desc`, every argument written out.
pub fn seventh_static_declaration(desc: &SamplerDesc, indent: &str) -> String {
    let (d, out) = desc.d3d12_accepts();
    let border = match desc.binding() {
        SamplerBinding::SeventhStatic { border } => border,
        _ => crate::d3d12_sampler::StaticBorderColor::OpaqueWhite,
    };
    let ignored = |used: bool| if used { "" } else { " (ignored by this filter)" };
    let mut text = range_comments(&out, indent);
    let _ = write!(
        text,
        "{indent}const CD3DX12_STATIC_SAMPLER_DESC custom(\n\
         {indent}    6, // shaderRegister: the first after the book's s0-s5\n\
         {indent}    {filter}, // filter\n\
         {indent}    {u}, // addressU\n\
         {indent}    {v}, // addressV\n\
         {indent}    {w}, // addressW\n\
         {indent}    {bias}, // mipLODBias\n\
         {indent}    {aniso}, // maxAnisotropy{aniso_note}\n\
         {indent}    {func}, // comparisonFunc{func_note}\n\
         {indent}    {border}, // borderColor{border_note}\n\
         {indent}    {min}, // minLOD\n\
         {indent}    {max}); // maxLOD\n",
        filter = d.filter.d3d12_name(),
        u = d.address_u.d3d12_name(),
        v = d.address_v.d3d12_name(),
        w = d.address_w.d3d12_name(),
        bias = cpp_float(d.mip_lod_bias),
        aniso = d.max_anisotropy,
        aniso_note = ignored(d.filter.is_anisotropic()),
        func = d.comparison_func.d3d12_name(),
        func_note = ignored(d.compares().is_some()),
        border = border.d3d12_name(),
        border_note = if d.border_used() { "" } else { " (no axis is BORDER)" },
        min = cpp_float(d.min_lod),
        max = cpp_float(d.max_lod),
    );
    text
}

/// The `D3D12_SAMPLER_DESC` of a heap sampler, filled in (statements).
pub fn heap_sampler_desc(desc: &SamplerDesc) -> String {
    let (d, out) = desc.d3d12_accepts();
    let c = d.border_color;
    let func_note = if d.compares().is_some() { "" } else { " // used only by COMPARISON_ filters" };
    let aniso_note = if d.filter.is_anisotropic() { "" } else { " // used only by ANISOTROPIC filters" };
    let mut text = range_comments(&out, "");
    let _ = write!(
        text,
        "D3D12_SAMPLER_DESC samplerDesc = {{}};\n\
         samplerDesc.Filter = {};\n\
         samplerDesc.AddressU = {};\n\
         samplerDesc.AddressV = {};\n\
         samplerDesc.AddressW = {};\n\
         samplerDesc.MipLODBias = {};\n\
         samplerDesc.MaxAnisotropy = {};{aniso_note}\n\
         samplerDesc.ComparisonFunc = {};{func_note}\n\
         samplerDesc.BorderColor[0] = {};\n\
         samplerDesc.BorderColor[1] = {};\n\
         samplerDesc.BorderColor[2] = {};\n\
         samplerDesc.BorderColor[3] = {};\n\
         samplerDesc.MinLOD = {};\n\
         samplerDesc.MaxLOD = {};\n",
        d.filter.d3d12_name(),
        d.address_u.d3d12_name(),
        d.address_v.d3d12_name(),
        d.address_w.d3d12_name(),
        cpp_float(d.mip_lod_bias),
        d.max_anisotropy,
        d.comparison_func.d3d12_name(),
        cpp_float(c[0]),
        cpp_float(c[1]),
        cpp_float(c[2]),
        cpp_float(c[3]),
        cpp_float(d.min_lod),
        cpp_float(d.max_lod),
    );
    text
}

/// The member a heap sampler needs (the book's apps have only an SRV heap).
pub const SAMPLER_HEAP_MEMBER: &str = "Microsoft::WRL::ComPtr<ID3D12DescriptorHeap> mSamplerHeap = nullptr;\n";

/// `BuildDescriptorHeaps`' lines that make the sampler heap and the sampler.
pub fn sampler_heap_lines(desc: &SamplerDesc, indent: &str) -> String {
    let lines = format!(
        "//\n\
         // The sampler heap: the sampler's BorderColor is none of the static border colours.\n\
         //\n\
         D3D12_DESCRIPTOR_HEAP_DESC samplerHeapDesc = {{}};\n\
         samplerHeapDesc.NumDescriptors = 1;\n\
         samplerHeapDesc.Type = D3D12_DESCRIPTOR_HEAP_TYPE_SAMPLER;\n\
         samplerHeapDesc.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE;\n\
         ThrowIfFailed(md3dDevice->CreateDescriptorHeap(&samplerHeapDesc, IID_PPV_ARGS(&mSamplerHeap)));\n\n\
         {}\
         md3dDevice->CreateSampler(&samplerDesc, mSamplerHeap->GetCPUDescriptorHandleForHeapStart());\n",
        heap_sampler_desc(desc)
    );
    indent_lines(&lines, indent)
}

pub(crate) fn indent_lines(text: &str, indent: &str) -> String {
    text.lines().map(|line| if line.is_empty() { "\n".to_owned() } else { format!("{indent}{line}\n") }).collect()
}

/// The sampler tab's C++: the sampler as it is declared where it goes.
pub fn cpp_listing(demo: Demo, desc: &SamplerDesc) -> Listing {
    let class = demo.class();
    let listing = Listing::new(super::Language::Cpp, demo);
    match desc.binding() {
        SamplerBinding::Book(preset) => listing.part(
            Placement::In { class, function: "GetStaticSamplers" },
            format!(
                "// One of the book's six static samplers, which GetStaticSamplers returns:\n{}",
                book_preset_declaration(preset, "", "")
            ),
        ),
        SamplerBinding::SeventhStatic { .. } => listing.part(
            Placement::In { class, function: "BuildRootSignature" },
            format!(
                "// None of the book's six, but a static sampler can hold it: a seventh, at s6,\n\
                 // passed beside the six (the root signature step shows where).\n{}",
                seventh_static_declaration(desc, "")
            ),
        ),
        SamplerBinding::Heap => listing
            .part(Placement::Member { class }, SAMPLER_HEAP_MEMBER)
            .part(Placement::In { class, function: "BuildDescriptorHeaps" }, sampler_heap_lines(desc, "")),
    }
}

/// The sampler tab's HLSL: the texture and sampler declarations, and the
/// sampling line. In the NormalMap demo the textures are Common.hlsl's
/// `gTextureMaps` (t0 is the sky's cube map): the sampler alone is declared
/// there where it is none of the six, and the pixel shader reads the diffuse map through it.
pub fn hlsl_listing(demo: Demo, dimension: SrvDimension, shown_layer: u32, desc: &SamplerDesc) -> Listing {
    if demo == Demo::NormalMap {
        let name = hlsl_name(demo, desc.binding());
        let read = match desc.compares() {
            Some(_) => format!(
                "float4 diffuseAlbedo = matData.DiffuseAlbedo * gTextureMaps[matData.DiffuseMapIndex].SampleCmp({name}, pin.TexC, pin.PosH.z);\n"
            ),
            None => format!(
                "float4 diffuseAlbedo = matData.DiffuseAlbedo * gTextureMaps[matData.DiffuseMapIndex].Sample({name}, pin.TexC);\n"
            ),
        };
        let declaration = match desc.binding() {
            SamplerBinding::Book(_) if desc.compares().is_none() => String::new(),
            _ => hlsl_declaration(demo, desc),
        };
        return Listing::new(super::Language::Hlsl, demo)
            .part(Placement::ShaderFile { file: "Common.hlsl" }, declaration)
            .part(Placement::PixelShader, format!("MaterialData matData = gMaterialData[gMaterialIndex];\n{read}"));
    }
    let mut declarations = format!("{} gDiffuseMap : register(t0);\n", dimension.hlsl_type());
    declarations.push_str(&hlsl_declaration(demo, desc));
    Listing::new(super::Language::Hlsl, demo)
        .part(Placement::ShaderFile { file: "Default.hlsl" }, declarations)
        .part(Placement::PixelShader, sample_lines(demo, "gDiffuseMap", dimension, shown_layer, desc, "gDiffuseAlbedo"))
}

/// The sampler as a texture of `dimension` sees it: a 1D or 2D texture (or a
/// 2D array, whose slice is an index) has no w to address, so AddressW does
/// not count; where taking AddressW = AddressU puts the sampler elsewhere
/// (pointClamp for CLAMP on u and v, no heap for a border on w alone), that
/// is the sampler the code builds. A volume's w counts; a cube map keeps its desc.
pub fn seen_by(desc: &SamplerDesc, dimension: SrvDimension) -> SamplerDesc {
    if matches!(
        dimension,
        SrvDimension::Texture3D { .. } | SrvDimension::TextureCube | SrvDimension::TextureCubeArray { .. }
    ) {
        return *desc;
    }
    let without_w = SamplerDesc { address_w: desc.address_u, ..*desc };
    if without_w.binding() != desc.binding() { without_w } else { *desc }
}

/// Why the code's sampler has another AddressW than the state's (see [`seen_by`]), in the words of `text`.
pub fn w_note(state: &SamplerDesc, code: &SamplerDesc, text: &CodeText) -> Option<String> {
    (state.address_w != code.address_w)
        .then(|| fill(text.binding_w_ignored, &[&state.address_w.d3d12_name(), &code.address_w.d3d12_name()]))
}

/// Why the sampler goes where it goes, in the words of `text` (the panel's note).
pub fn binding_note(desc: &SamplerDesc, text: &CodeText) -> String {
    match desc.binding() {
        SamplerBinding::Book(preset) => fill(text.binding_book, &[&preset.label()]),
        SamplerBinding::SeventhStatic { border } => fill(text.binding_seventh, &[&border.d3d12_name()]),
        SamplerBinding::Heap => {
            let c = desc.d3d12_accepts().0.border_color;
            fill(text.binding_heap, &[&format!("{}, {}, {}, {}", c[0], c[1], c[2], c[3])])
        }
    }
}

/// The out-of-range values, in the words of `text` (the panel's warnings).
pub fn range_notes(desc: &SamplerDesc, text: &CodeText) -> Vec<String> {
    desc.d3d12_accepts().1.iter().map(|o| fill(text.out_of_range, &[&range_words(o, text)])).collect()
}

/// One out-of-range value in the words of `text` (the code's own comment is [`OutOfRange::comment`]).
fn range_words(out: &OutOfRange, text: &CodeText) -> String {
    match *out {
        OutOfRange::MipLodBias { value, clamped } => {
            fill(text.range_mip_lod_bias, &[&value.to_string(), &clamped.to_string()])
        }
        OutOfRange::MaxAnisotropy { value, clamped } => {
            fill(text.range_max_anisotropy, &[&value.to_string(), &clamped.to_string()])
        }
        OutOfRange::MinAboveMax { min_lod, max_lod } => {
            fill(text.range_min_above_max, &[&min_lod.to_string(), &max_lod.to_string()])
        }
        OutOfRange::BorderColor { component, value, clamped } => {
            fill(text.range_border_color, &[&component.to_string(), &value.to_string(), &clamped.to_string()])
        }
        OutOfRange::NotANumber { field } => fill(text.range_nan, &[&field.to_string()]),
    }
}
