//! The C++ and HLSL that build and use a texture transform, filled with the
//! current values: the matrix (XMMatrixScaling, XMMatrixRotationZ,
//! XMMatrixTranslation, in DirectXMath's row-vector order), its transpose
//! into the constant buffer (UpdateObjectCBs / UpdateMaterialCBs), the
//! per-frame animation (AnimateMaterials, with the wrap), and the vertex
//! shader's line.

use crate::texture_transform::{Pivot, TextureTransform};
use std::fmt::Write as _;

/// Which constant the transform is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TransformKind {
    /// `gTexTransform`: per render item (`ObjectConstants::TexTransform`).
    Object,
    /// `gMatTransform`: per material (`MaterialConstants::MatTransform`).
    Material,
}

fn f(value: f32) -> String {
    format!("{value:?}f")
}

/// The DirectXMath expression of the transform's matrix (row vectors: the
/// scale is applied first, so it comes first).
pub fn xm_matrix(t: &TextureTransform) -> String {
    let mut terms = vec![format!("XMMatrixScaling({}, {}, 1.0f)", f(t.scale[0]), f(t.scale[1]))];
    if t.rotation_degrees != 0.0 || t.rotation_degrees_per_second != 0.0 {
        let angle = format!("XMConvertToRadians({})", f(t.rotation_degrees));
        match t.pivot {
            Pivot::Origin => terms.push(format!("XMMatrixRotationZ({angle})")),
            Pivot::Center => {
                terms.push("XMMatrixTranslation(-0.5f, -0.5f, 0.0f)".to_owned());
                terms.push(format!("XMMatrixRotationZ({angle})"));
                terms.push("XMMatrixTranslation(0.5f, 0.5f, 0.0f)".to_owned());
            }
        }
    }
    if t.translation != [0.0, 0.0] {
        terms.push(format!("XMMatrixTranslation({}, {}, 0.0f)", f(t.translation[0]), f(t.translation[1])));
    }
    terms.join(" *\n    ")
}

/// The C++ for `name`'s transform: building it, uploading it transposed,
/// and (if it moves) animating it each frame.
pub fn cpp(kind: TransformKind, name: &str, t: &TextureTransform) -> String {
    let mut text = String::new();
    let (owner, field, cb, update) = match kind {
        TransformKind::Object => (format!("{name}Ritem"), "TexTransform", "objConstants", "UpdateObjectCBs"),
        TransformKind::Material => {
            (format!("mMaterials[\"{name}\"]"), "MatTransform", "matConstants", "UpdateMaterialCBs")
        }
    };
    let arrow = "->";
    let _ = writeln!(
        text,
        "// Build{}: the matrix (DirectXMath multiplies row vectors, left first)",
        match kind {
            TransformKind::Object => "RenderItems",
            TransformKind::Material => "Materials",
        }
    );
    let _ = writeln!(text, "XMStoreFloat4x4(&{owner}{arrow}{field},\n    {});\n", xm_matrix(t));
    let _ = writeln!(
        text,
        "// {update}: HLSL reads constant buffers column-major, so the matrix goes up transposed\n\
         XMMATRIX {lower} = XMLoadFloat4x4(&{source}{arrow}{field});\n\
         XMStoreFloat4x4(&{cb}.{field}, XMMatrixTranspose({lower}));",
        lower = if kind == TransformKind::Object { "texTransform" } else { "matTransform" },
        source = if kind == TransformKind::Object { "e" } else { "mat" },
    );
    if t.is_animated() {
        let [du, dv] = t.translation_per_second;
        let _ = write!(
            text,
            "\n// AnimateMaterials, every frame: move the translation (row 3) and keep it in [0, 1)\n\
             XMFLOAT4X4& m = {owner}{arrow}{field};\n\
             m(3, 0) += {du} * gt.DeltaTime();\n\
             m(3, 1) += {dv} * gt.DeltaTime();\n",
            du = f(du),
            dv = f(dv),
        );
        if t.wrap_translation {
            text.push_str("if (m(3, 0) >= 1.0f) m(3, 0) -= 1.0f;\nif (m(3, 1) >= 1.0f) m(3, 1) -= 1.0f;\n");
        }
        if t.rotation_degrees_per_second != 0.0 {
            let _ = writeln!(
                text,
                "// and the spin: rebuild the matrix with the angle {} + {} x time",
                f(t.rotation_degrees),
                f(t.rotation_degrees_per_second)
            );
        }
        match kind {
            TransformKind::Material => {
                let _ = writeln!(text, "{owner}{arrow}NumFramesDirty = gNumFrameResources; // upload it again");
            }
            TransformKind::Object => {
                let _ = writeln!(
                    text,
                    "{owner}{arrow}NumFramesDirty = gNumFrameResources; // UpdateObjectCBs uploads it again"
                );
            }
        }
    }
    text
}

/// The vertex shader's lines (Default.hlsl) that apply both transforms.
pub const VERTEX_SHADER: &str = "// Default.hlsl, VS: object transform first, then the material's\n\
float4 texC = mul(float4(vin.TexC, 0.0f, 1.0f), gTexTransform);\n\
vout.TexC = mul(texC, gMatTransform).xy;\n";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiling_and_scrolling_in_the_books_calls() {
        let tiling = TextureTransform::tiling(2.0, 3.0);
        let code = cpp(TransformKind::Object, "box", &tiling);
        assert!(
            code.contains("XMStoreFloat4x4(&boxRitem->TexTransform,\n    XMMatrixScaling(2.0f, 3.0f, 1.0f));"),
            "{code}"
        );
        assert!(code.contains("XMStoreFloat4x4(&objConstants.TexTransform, XMMatrixTranspose(texTransform));"));
        assert!(!code.contains("AnimateMaterials"));
        let water = TextureTransform { translation_per_second: [0.1, 0.02], ..TextureTransform::default() };
        let code = cpp(TransformKind::Material, "water", &water);
        assert!(code.contains("m(3, 0) += 0.1f * gt.DeltaTime();"), "{code}");
        assert!(code.contains("if (m(3, 0) >= 1.0f) m(3, 0) -= 1.0f;"));
        assert!(code.contains("XMStoreFloat4x4(&matConstants.MatTransform, XMMatrixTranspose(matTransform));"));
        let turned = TextureTransform { rotation_degrees: 45.0, pivot: Pivot::Center, ..TextureTransform::default() };
        assert!(
            xm_matrix(&turned).contains(
                "XMMatrixTranslation(-0.5f, -0.5f, 0.0f) *\n    XMMatrixRotationZ(XMConvertToRadians(45.0f))"
            )
        );
        assert!(VERTEX_SHADER.contains("mul(float4(vin.TexC, 0.0f, 1.0f), gTexTransform)"));
    }
}
