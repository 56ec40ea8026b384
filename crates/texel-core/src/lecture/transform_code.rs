//! The C++ and HLSL that build and use a texture transform, filled with the
//! current values: the matrix (XMMatrixScaling, XMMatrixRotationZ,
//! XMMatrixTranslation, in DirectXMath's row-vector order) where the render
//! item or material is built, its transpose into the constant buffer
//! (UpdateObjectCBs / UpdateMaterialCBs, or the NormalMap demo's material
//! buffer), the per-frame animation (AnimateMaterials, with a wrap that
//! holds for either direction), and the vertex shader's lines.
//!
//! An animated object's transform is reached each frame through a pointer
//! kept when its render item was built (the TexWaves demo keeps
//! `mWavesRitem` so): the item's `unique_ptr` is moved into `mAllRitems`.

use super::code_path::{Demo, Language, Listing, Placement};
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
    if value.is_finite() { format!("{value:?}f") } else { "0.0f".to_owned() }
}

/// The DirectXMath expression of the matrix (row vectors: the scale is
/// applied first, so it comes first), with `angle` and `translation` as given.
fn xm_expression(t: &TextureTransform, angle: Option<&str>, translation: Option<[&str; 2]>) -> String {
    let mut terms = vec![format!("XMMatrixScaling({}, {}, 1.0f)", f(t.scale[0]), f(t.scale[1]))];
    let rotates = t.rotation_degrees != 0.0 || t.rotation_degrees_per_second != 0.0;
    if rotates {
        let angle = angle.map_or_else(|| format!("XMConvertToRadians({})", f(t.rotation_degrees)), str::to_owned);
        match t.pivot {
            Pivot::Origin => terms.push(format!("XMMatrixRotationZ({angle})")),
            Pivot::Center => {
                terms.push("XMMatrixTranslation(-0.5f, -0.5f, 0.0f)".to_owned());
                terms.push(format!("XMMatrixRotationZ({angle})"));
                terms.push("XMMatrixTranslation(0.5f, 0.5f, 0.0f)".to_owned());
            }
        }
    }
    match translation {
        Some([u, v]) => terms.push(format!("XMMatrixTranslation({u}, {v}, 0.0f)")),
        None if t.translation != [0.0, 0.0] => {
            terms.push(format!("XMMatrixTranslation({}, {}, 0.0f)", f(t.translation[0]), f(t.translation[1])))
        }
        None => {}
    }
    terms.join(" *\n    ")
}

/// The DirectXMath expression of the transform's matrix at time 0.
pub fn xm_matrix(t: &TextureTransform) -> String {
    xm_expression(t, None, None)
}

/// `boxRitem` / `mBoxRitem` for the object `name`.
fn ritem_names(name: &str) -> (String, String) {
    let safe: String = name.chars().filter(char::is_ascii_alphanumeric).collect();
    let safe = if safe.is_empty() { "item".to_owned() } else { safe };
    let mut chars = safe.chars();
    let capital = chars.next().map(|c| c.to_ascii_uppercase().to_string() + chars.as_str()).unwrap_or_default();
    (format!("{safe}Ritem"), format!("m{capital}Ritem"))
}

/// Where the transform is built: BuildRenderItems for an object (keeping a
/// pointer when it moves), BuildMaterials for a material.
fn build_part(kind: TransformKind, name: &str, t: &TextureTransform) -> String {
    match kind {
        TransformKind::Object => {
            let (local, member) = ritem_names(name);
            let mut text = format!(
                "auto {local} = std::make_unique<RenderItem>();\n\
                 // The matrix (DirectXMath multiplies row vectors, left first):\n\
                 XMStoreFloat4x4(&{local}->TexTransform,\n    {});\n",
                xm_matrix(t)
            );
            if t.is_animated() {
                let _ = writeln!(
                    text,
                    "// AnimateMaterials changes it every frame: keep a pointer, since {local} is moved below.\n{member} = {local}.get();"
                );
            }
            let _ = write!(
                text,
                "// ... the rest of the item as the book builds it, then:\nmAllRitems.push_back(std::move({local}));\n"
            );
            text
        }
        TransformKind::Material => format!(
            "auto {name} = std::make_unique<Material>();\n\
             // The matrix (DirectXMath multiplies row vectors, left first):\n\
             XMStoreFloat4x4(&{name}->MatTransform,\n    {});\n\
             // ... the rest of the material as the book builds it, then:\n\
             mMaterials[\"{name}\"] = std::move({name});\n",
            xm_matrix(t)
        ),
    }
}

/// The constant buffer update, which uploads the matrix transposed.
fn update_part(kind: TransformKind, demo: Demo) -> (&'static str, String) {
    match (kind, demo) {
        (TransformKind::Object, _) => {
            // NormalMap's cbPerObject also carries the item's material index (gMaterialIndex).
            let material_index = if demo == Demo::NormalMap {
                "\x20       objConstants.MaterialIndex = e->Mat->MatCBIndex; // gMaterialIndex picks the MaterialData\n"
            } else {
                ""
            };
            (
                "UpdateObjectCBs",
                format!(
                    "auto currObjectCB = mCurrFrameResource->ObjectCB.get();\n\
                     for (auto& e : mAllRitems)\n\
                     {{\n\
                     \x20   if (e->NumFramesDirty > 0)\n\
                     \x20   {{\n\
                     \x20       XMMATRIX world = XMLoadFloat4x4(&e->World);\n\
                     \x20       XMMATRIX texTransform = XMLoadFloat4x4(&e->TexTransform);\n\
                     \x20       ObjectConstants objConstants;\n\
                     \x20       XMStoreFloat4x4(&objConstants.World, XMMatrixTranspose(world));\n\
                     \x20       // HLSL reads constant buffers column-major, so the matrices go up transposed.\n\
                     \x20       XMStoreFloat4x4(&objConstants.TexTransform, XMMatrixTranspose(texTransform));\n\
                     {material_index}\
                     \x20       currObjectCB->CopyData(e->ObjCBIndex, objConstants);\n\
                     \x20       e->NumFramesDirty--;\n\
                     \x20   }}\n\
                     }}\n"
                ),
            )
        }
        (TransformKind::Material, Demo::NormalMap) => ("UpdateMaterialBuffer", material_update(true)),
        (TransformKind::Material, _) => ("UpdateMaterialCBs", material_update(false)),
    }
}

/// UpdateMaterialCBs (chapter 9's constant buffer) or UpdateMaterialBuffer
/// (the NormalMap demo's structured buffer, which also carries the map indices).
fn material_update(buffer: bool) -> String {
    let (source, constants, var, why) = if buffer {
        (
            "MaterialBuffer",
            "MaterialData",
            "matData",
            "HLSL reads the structured buffer's matrices column-major too: transposed.",
        )
    } else {
        (
            "MaterialCB",
            "MaterialConstants",
            "matConstants",
            "HLSL reads constant buffers column-major, so the matrix goes up transposed.",
        )
    };
    let indices = if buffer {
        "        matData.DiffuseMapIndex = mat->DiffuseSrvHeapIndex;\n        matData.NormalMapIndex = mat->NormalSrvHeapIndex;\n"
    } else {
        ""
    };
    format!(
        "auto currMaterial = mCurrFrameResource->{source}.get();\n\
         for (auto& e : mMaterials)\n\
         {{\n\
         \x20   Material* mat = e.second.get();\n\
         \x20   if (mat->NumFramesDirty > 0)\n\
         \x20   {{\n\
         \x20       XMMATRIX matTransform = XMLoadFloat4x4(&mat->MatTransform);\n\
         \x20       {constants} {var};\n\
         \x20       {var}.DiffuseAlbedo = mat->DiffuseAlbedo;\n\
         \x20       {var}.FresnelR0 = mat->FresnelR0;\n\
         \x20       {var}.Roughness = mat->Roughness;\n\
         \x20       // {why}\n\
         \x20       XMStoreFloat4x4(&{var}.MatTransform, XMMatrixTranspose(matTransform));\n\
         {indices}\
         \x20       currMaterial->CopyData(mat->MatCBIndex, {var});\n\
         \x20       mat->NumFramesDirty--;\n\
         \x20   }}\n\
         }}\n"
    )
}

/// AnimateMaterials' lines: scroll (and wrap for either sign), or rebuild
/// the matrix from the total time when it also spins.
fn animate_part(kind: TransformKind, name: &str, t: &TextureTransform) -> String {
    let (target, dirty, decl) = match kind {
        TransformKind::Object => {
            let (_, member) = ritem_names(name);
            (format!("{member}->TexTransform"), format!("{member}->NumFramesDirty"), String::new())
        }
        TransformKind::Material => (
            format!("{name}Mat->MatTransform"),
            format!("{name}Mat->NumFramesDirty"),
            format!("auto {name}Mat = mMaterials[\"{name}\"].get();\n"),
        ),
    };
    let [du, dv] = t.translation_per_second;
    let mut text = decl;
    if t.rotation_degrees_per_second != 0.0 {
        let wrap = |axis: &str| if t.wrap_translation { format!("{axis} -= floorf({axis});\n") } else { String::new() };
        let _ = write!(
            text,
            "// It spins: rebuild the matrix from the total time (angle {a} + {spin} per second).\n\
             float t = gt.TotalTime();\n\
             float tu = {u} + {du} * t;\n\
             float tv = {v} + {dv} * t;\n\
             {wrap_u}{wrap_v}\
             float angle = XMConvertToRadians({a} + {spin} * t);\n\
             XMStoreFloat4x4(&{target},\n    {matrix});\n",
            a = f(t.rotation_degrees),
            spin = f(t.rotation_degrees_per_second),
            u = f(t.translation[0]),
            v = f(t.translation[1]),
            du = f(du),
            dv = f(dv),
            wrap_u = wrap("tu"),
            wrap_v = wrap("tv"),
            matrix = xm_expression(t, Some("angle"), Some(["tu", "tv"])),
        );
    } else {
        let _ = write!(
            text,
            "// Scroll: move the translation (row 3) by the distance of this frame.\n\
             XMFLOAT4X4& m = {target};\n\
             m(3, 0) += {du} * gt.DeltaTime();\n\
             m(3, 1) += {dv} * gt.DeltaTime();\n",
            du = f(du),
            dv = f(dv),
        );
        if t.wrap_translation {
            text.push_str(
                "// Keep it in [0, 1) whichever way it scrolls (the book's `if (tu >= 1.0f) tu -= 1.0f;` holds only for a positive speed).\n\
                 m(3, 0) -= floorf(m(3, 0));\n\
                 m(3, 1) -= floorf(m(3, 1));\n",
            );
        }
    }
    let _ = writeln!(text, "{dirty} = gNumFrameResources; // upload it again");
    text
}

/// The C++ for `name`'s transform in `demo`: building it, uploading it
/// transposed, and (if it moves) animating it each frame.
pub fn cpp(kind: TransformKind, name: &str, t: &TextureTransform, demo: Demo) -> Listing {
    let class = demo.class();
    let mut listing = Listing::new(Language::Cpp, demo);
    if kind == TransformKind::Object && t.is_animated() {
        let (local, member) = ritem_names(name);
        listing = listing.part(
            Placement::Member { class },
            format!("// A pointer to the item AnimateMaterials changes ({local} is moved into mAllRitems):\nRenderItem* {member} = nullptr;\n"),
        );
    }
    let build = match kind {
        TransformKind::Object => "BuildRenderItems",
        TransformKind::Material => "BuildMaterials",
    };
    listing = listing.part(Placement::In { class, function: build }, build_part(kind, name, t));
    let (update, code) = update_part(kind, demo);
    listing = listing.part(Placement::In { class, function: update }, code);
    if t.is_animated() {
        listing = listing.part(Placement::In { class, function: "AnimateMaterials" }, animate_part(kind, name, t));
    }
    listing
}

/// The vertex shader's lines (the demo's Default.hlsl) that apply both transforms.
pub fn vertex_shader(demo: Demo) -> Listing {
    let code = match demo {
        Demo::NormalMap => {
            "// Default.hlsl (NormalMap), VS: the object's transform first, then the material's (from the material buffer).\n\
             MaterialData matData = gMaterialData[gMaterialIndex];\n\
             float4 texC = mul(float4(vin.TexC, 0.0f, 1.0f), gTexTransform);\n\
             vout.TexC = mul(texC, matData.MatTransform).xy;\n"
        }
        _ => {
            "// Default.hlsl, VS: the object's transform first, then the material's.\n\
             float4 texC = mul(float4(vin.TexC, 0.0f, 1.0f), gTexTransform);\n\
             vout.TexC = mul(texC, gMatTransform).xy;\n"
        }
    };
    Listing::new(Language::Hlsl, demo).part(Placement::VertexShader, code)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiling_and_scrolling_in_the_books_calls() {
        let tiling = TextureTransform::tiling(2.0, 3.0);
        let code = cpp(TransformKind::Object, "box", &tiling, Demo::TexWaves).text();
        assert!(
            code.contains("XMStoreFloat4x4(&boxRitem->TexTransform,\n    XMMatrixScaling(2.0f, 3.0f, 1.0f));"),
            "{code}"
        );
        assert!(code.contains("XMStoreFloat4x4(&objConstants.TexTransform, XMMatrixTranspose(texTransform));"));
        assert!(!code.contains("AnimateMaterials") && !code.contains("mBoxRitem"));
        let water = TextureTransform { translation_per_second: [0.1, 0.02], ..TextureTransform::default() };
        let code = cpp(TransformKind::Material, "water", &water, Demo::TexWaves).text();
        assert!(code.contains("m(3, 0) += 0.1f * gt.DeltaTime();"), "{code}");
        assert!(code.contains("m(3, 0) -= floorf(m(3, 0));"));
        assert!(code.contains("XMStoreFloat4x4(&matConstants.MatTransform, XMMatrixTranspose(matTransform));"));
        let turned = TextureTransform { rotation_degrees: 45.0, pivot: Pivot::Center, ..TextureTransform::default() };
        assert!(
            xm_matrix(&turned).contains(
                "XMMatrixTranslation(-0.5f, -0.5f, 0.0f) *\n    XMMatrixRotationZ(XMConvertToRadians(45.0f))"
            )
        );
        assert!(vertex_shader(Demo::Crate).text().contains("mul(float4(vin.TexC, 0.0f, 1.0f), gTexTransform)"));
        assert!(vertex_shader(Demo::NormalMap).text().contains("matData.MatTransform"));
    }

    #[test]
    fn an_animated_object_is_reached_through_a_kept_pointer_and_wraps_both_ways() {
        let scroll = TextureTransform { translation_per_second: [-0.25, 0.0], ..TextureTransform::default() };
        let listing = cpp(TransformKind::Object, "box", &scroll, Demo::Crate);
        let code = listing.text();
        assert!(code.contains("RenderItem* mBoxRitem = nullptr;"), "{code}");
        assert!(code.contains("mBoxRitem = boxRitem.get();"));
        let animate = &listing.parts.last().expect("animate").code;
        assert!(
            animate.contains("XMFLOAT4X4& m = mBoxRitem->TexTransform;") && !animate.contains("boxRitem->"),
            "{animate}"
        );
        assert!(animate.contains("m(3, 0) -= floorf(m(3, 0));"));
        let spin =
            TextureTransform { rotation_degrees_per_second: 30.0, pivot: Pivot::Center, ..TextureTransform::default() };
        let code = cpp(TransformKind::Material, "fire", &spin, Demo::Crate).text();
        assert!(code.contains("float angle = XMConvertToRadians(0.0f + 30.0f * t);"), "{code}");
        assert!(code.contains("XMMatrixRotationZ(angle)"));
    }
}
