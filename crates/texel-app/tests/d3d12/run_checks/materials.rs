//! The materials after the listing's BuildMaterials lines, and the object
//! constants the listings fill.

use super::{Function, code_lines, functions};
use crate::d3d12::book;
use std::collections::BTreeMap;
use texel_core::lecture::code_path::{Demo, Listing};

/// The materials after the listing's BuildMaterials lines: the book's with
/// the listing's assignments, a material the listing makes in place of the
/// book's of that name or beside them.
pub(super) fn check_materials(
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
            if let Some((name, value)) = line.split_once(&format!("->{field} = "))
                && let Ok(v) = value.trim_end_matches(';').parse()
            {
                fields.entry(name.trim().to_owned()).or_default().insert(field.to_owned(), v);
            }
        }
    }
    // A material the listing makes under a book name takes the place of the book's lines for it.
    let mut all: BTreeMap<String, BTreeMap<String, i64>> = BTreeMap::new();
    for (name, cb, diffuse, normal) in book {
        let entry = all.entry((*name).to_owned()).or_default();
        entry.insert("MatCBIndex".to_owned(), i64::from(*cb));
        entry.insert("DiffuseSrvHeapIndex".to_owned(), i64::from(*diffuse));
        if let Some(n) = normal {
            entry.insert("NormalSrvHeapIndex".to_owned(), i64::from(*n));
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
pub(super) fn check_object_constants(demo: Demo, listing: &Listing, problems: &mut Vec<String>) {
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
