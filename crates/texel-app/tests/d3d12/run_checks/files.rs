//! The files LoadTextures loads, the texconv and texassemble lines that
//! write them, and the views of the resources made from them.

use super::{Function, code_lines};
use crate::d3d12::book;
use std::collections::BTreeMap;
use texel_core::lecture::code_path::{CodeFacts, Demo, Listing, SrvDimension};

/// The files a LoadTextures loads: (key, file without `.dds`).
pub(super) fn loads(program: &[Function]) -> Option<Vec<(String, String)>> {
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

pub(super) fn commands(listing: &Listing) -> BTreeMap<String, Written> {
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
pub(super) struct Resource {
    file: String,
    format: Option<String>,
    mips: Option<u32>,
}

pub(super) fn resources(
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
pub(super) fn check_files(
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
pub(super) fn check_views(
    f: &Function,
    resources: &BTreeMap<String, Resource>,
    context: &str,
    problems: &mut Vec<String>,
) {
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
