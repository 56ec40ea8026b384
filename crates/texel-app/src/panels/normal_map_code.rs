//! The normal-map code panel: the lecture's HLSL (NormalMap.hlsl: VertexIn
//! with TangentU, NormalSampleToWorldSpace) beside the WGSL that runs here,
//! cut from the scene's own shader so the two cannot drift apart.

use texel_render::scenes::normal_map::SHADER;

/// The book's NormalMap.hlsl, the parts the lecture's slides show.
pub const LECTURE_HLSL: &str = "struct VertexIn
{
    float3 PosL     : POSITION;
    float3 NormalL  : NORMAL;
    float2 TexC     : TEXCOORD;
    float3 TangentU : TANGENT;
};

// Transforms a normal map sample to world space.
float3 NormalSampleToWorldSpace(float3 normalMapSample, float3 unitNormalW, float3 tangentW)
{
    // Uncompress each component from [0,1] to [-1,1].
    float3 normalT = 2.0f*normalMapSample - 1.0f;

    // Build orthonormal basis.
    float3 N = unitNormalW;
    float3 T = normalize(tangentW - dot(tangentW, N)*N);
    float3 B = cross(N, T);

    float3x3 TBN = float3x3(T, B, N);

    // Transform from tangent space to world space.
    float3 bumpedNormalW = mul(normalT, TBN);

    return bumpedNormalW;
}

// In the pixel shader:
float4 normalMapSample = gNormalMap.Sample(gsamAnisotropicWrap, pin.TexC);
float3 bumpedNormalW = NormalSampleToWorldSpace(normalMapSample.rgb, pin.NormalW, pin.TangentW);
// Alpha of the normal map is the gloss mask.
const float shininess = (1.0f - roughness) * normalMapSample.a;
";

/// The WGSL functions (and structs) named `names`, cut from `source`: each
/// from its `fn name(` or `struct name {` line to the closing brace at column 0.
pub fn excerpt(source: &str, names: &[&str]) -> String {
    let lines: Vec<&str> = source.lines().collect();
    let mut out = String::new();
    for name in names {
        let start = lines
            .iter()
            .position(|l| l.starts_with(&format!("fn {name}(")) || l.starts_with(&format!("struct {name} {{")));
        let Some(start) = start else { continue };
        // Keep the comment lines right above it.
        let mut first = start;
        while first > 0 && lines[first - 1].starts_with("//") {
            first -= 1;
        }
        let Some(end) = lines[start..].iter().position(|l| *l == "}") else {
            continue;
        };
        for line in &lines[first..=start + end] {
            out.push_str(line);
            out.push('\n');
        }
        out.push('\n');
    }
    out
}

pub fn ui(ui: &mut egui::Ui) {
    let words = crate::i18n::ui();
    let wgsl = excerpt(SHADER, &["VertexIn", "decode_tangent_normal", "normal_sample_to_world_space"]);
    for (title, text) in [(words.normal_code_hlsl, LECTURE_HLSL), (words.normal_code_wgsl, wgsl.as_str())] {
        ui.horizontal(|ui| {
            ui.strong(title);
            if ui.small_button(words.copy).clicked() {
                ui.ctx().copy_text(text.to_owned());
            }
        });
        let mut shown = text;
        ui.add(egui::TextEdit::multiline(&mut shown).code_editor().desired_rows(4).desired_width(f32::INFINITY));
    }
    ui.weak(words.normal_code_column_major);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_excerpt_holds_the_tbn_code_of_the_running_shader() {
        let wgsl = excerpt(SHADER, &["VertexIn", "normal_sample_to_world_space"]);
        assert!(wgsl.contains("struct VertexIn {"), "{wgsl}");
        assert!(wgsl.contains("fn normal_sample_to_world_space("), "{wgsl}");
        assert!(wgsl.contains("cross("), "B = N x T is in it: {wgsl}");
        assert!(wgsl.trim_end().ends_with('}'));
    }
}
