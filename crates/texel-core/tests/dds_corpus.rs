//! Third-party DDS corpus: every `.dds` under `$TEXEL_DDS_CORPUS` (CI sets
//! `../shared/corpus/dds`, relative to the workspace root) either decodes in
//! full (every level, layer, face and slice) or is refused with a typed
//! error; none may panic. Level 0 is compared with the reference PNG beside
//! it where one exists (image-rs layout: `images/dds/G/N.dds` has
//! `reference/dds/G/N.dds.HASH.png`): BC6H / BC7 exact, BC1-BC5 within 1/255,
//! everything else exact (within 1/255 where the reference is 16-bit and we
//! decode to 8).
//!
//! Run: `TEXEL_DDS_CORPUS=../shared/corpus/dds cargo test -p texel-core --test dds_corpus -- --nocapture`

use std::collections::BTreeMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use image::DynamicImage;
use texel_core::dds::{DdsFile, DdsLimits, DecodedPixels};

enum Outcome {
    Decoded { surfaces: u32, compared: Option<String> },
    Refused { kind: &'static str, message: String },
    Mismatch(String),
}

#[test]
fn third_party_corpus() {
    let Some(var) = std::env::var_os("TEXEL_DDS_CORPUS") else {
        println!(
            "dds_corpus: skipped, TEXEL_DDS_CORPUS is not set (point it at a folder of .dds files, e.g. ../shared/corpus/dds)"
        );
        return;
    };
    let root = resolve(Path::new(&var));
    assert!(
        root.is_dir(),
        "TEXEL_DDS_CORPUS={} is not a folder (looked at {})",
        Path::new(&var).display(),
        root.display()
    );
    let mut files = Vec::new();
    collect_dds(&root, &mut files);
    files.sort();
    assert!(!files.is_empty(), "no .dds files under {}", root.display());

    let mut decoded = 0;
    let mut compared = 0;
    let mut cross_checked = 0;
    let mut surfaces = 0;
    let mut refused: BTreeMap<&'static str, Vec<String>> = BTreeMap::new();
    let mut failures = Vec::new();
    for path in &files {
        let name = path.strip_prefix(&root).unwrap_or(path).display().to_string();
        let bytes = match std::fs::read(path) {
            Ok(bytes) => bytes,
            Err(error) => {
                failures.push(format!("{name}: cannot read: {error}"));
                continue;
            }
        };
        match catch_unwind(AssertUnwindSafe(|| check(path, &bytes))) {
            Ok(Outcome::Decoded { surfaces: n, compared: note }) => {
                decoded += 1;
                surfaces += n;
                match note {
                    Some(note) => {
                        if note.contains("dds crate") {
                            cross_checked += 1;
                        } else {
                            compared += 1;
                        }
                        println!("  decoded  {name}: {n} surface(s), level 0 {note}");
                    }
                    None => println!("  decoded  {name}: {n} surface(s), no reference"),
                }
            }
            Ok(Outcome::Refused { kind, message }) => {
                println!("  refused  {name}: [{kind}] {message}");
                refused.entry(kind).or_default().push(name);
            }
            Ok(Outcome::Mismatch(message)) => {
                println!("  MISMATCH {name}: {message}");
                failures.push(format!("{name}: {message}"));
            }
            Err(panic) => {
                let text = panic
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| panic.downcast_ref::<&str>().map(|s| (*s).to_owned()))
                    .unwrap_or_default();
                println!("  PANIC    {name}: {text}");
                failures.push(format!("{name}: panicked: {text}"));
            }
        }
    }
    println!(
        "dds_corpus: {} files under {}: {decoded} decoded ({surfaces} surfaces), {} refused; level 0 compared with a reference PNG: {compared}, BC6H checked against the dds crate's decoder: {cross_checked}",
        files.len(),
        root.canonicalize().unwrap_or_else(|_| root.clone()).display(),
        refused.values().map(Vec::len).sum::<usize>()
    );
    for (kind, names) in &refused {
        println!("  refused [{kind}]: {} ({})", names.len(), names.join(", "));
    }
    assert!(failures.is_empty(), "{} corpus file(s) failed:\n{}", failures.len(), failures.join("\n"));
}

/// A relative path is tried from the current folder (the crate, under
/// `cargo test`), then from the workspace root (what CI means).
fn resolve(path: &Path) -> PathBuf {
    if path.is_absolute() || path.is_dir() {
        return path.to_path_buf();
    }
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(path)
}

fn collect_dds(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            collect_dds(&path, out);
        } else if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("dds")) {
            out.push(path);
        }
    }
}

fn check(path: &Path, bytes: &[u8]) -> Outcome {
    let file = match DdsFile::parse(bytes, &DdsLimits::default()) {
        Ok(file) => file,
        Err(error) => {
            return Outcome::Refused { kind: error.kind(), message: error.to_string() };
        }
    };
    let _ = serde_json::to_string(&file.info());
    let mut count = 0;
    for layer in 0..file.array_size() {
        for face in 0..file.faces() {
            for mip in 0..file.mip_levels() {
                let (_, _, depth) = file.mip_size(mip);
                for slice in 0..depth {
                    if let Err(error) = file.decode(layer, face, mip, slice) {
                        return Outcome::Refused {
                            kind: error.kind(),
                            message: format!("layer {layer} face {face} mip {mip} slice {slice}: {error}"),
                        };
                    }
                    count += 1;
                }
            }
            if !file.is_volume()
                && let Err(error) = file.to_texture2d(layer, face)
            {
                return Outcome::Mismatch(format!("decodes, but to_texture2d fails: {error}"));
            }
        }
    }
    let Some(reference) = find_reference(path) else {
        if file.is_float() && file.bc_format().is_some() {
            return match cross_check_bc6h(bytes, &file) {
                Ok(note) => Outcome::Decoded { surfaces: count, compared: Some(note) },
                Err(message) => Outcome::Mismatch(message),
            };
        }
        return Outcome::Decoded { surfaces: count, compared: None };
    };
    match compare(&file, &reference) {
        Ok(note) => Outcome::Decoded { surfaces: count, compared: Some(note) },
        Err(message) => Outcome::Mismatch(message),
    }
}

/// BC6H files have no PNG reference (floats): compare level 0 with the
/// `dds` crate's own BC6H decoder instead, an independent implementation.
/// Both follow the spec, so they must agree exactly.
fn cross_check_bc6h(bytes: &[u8], file: &DdsFile) -> Result<String, String> {
    let ours = match file.decode(0, 0, 0, 0).map_err(|e| e.to_string())?.pixels {
        DecodedPixels::RgbaF32 { pixels } => pixels,
        DecodedPixels::Rgba8 { .. } => return Err("BC6H decoded to RGBA8".into()),
    };
    let mut decoder = dds::Decoder::new(bytes).map_err(|e| format!("the dds crate cannot read it: {e}"))?;
    let size = decoder.main_size();
    let mut theirs = vec![0f32; ours.len()];
    let view =
        dds::ImageViewMut::new(bytemuck_cast(&mut theirs), size, dds::ColorFormat::RGBA_F32).ok_or("size mismatch")?;
    decoder.read_surface(view).map_err(|e| format!("the dds crate cannot decode it: {e}"))?;
    let differing = ours.iter().zip(&theirs).filter(|(a, b)| a.to_bits() != b.to_bits()).count();
    if differing > 0 {
        return Err(format!("BC6H: {differing} values differ from the dds crate's decoder"));
    }
    Ok(format!("matches the dds crate's BC6H decoder exactly ({} values)", ours.len()))
}

fn bytemuck_cast(values: &mut [f32]) -> &mut [u8] {
    // Safe reinterpretation without `unsafe`: f32 -> 4 bytes each, via bytemuck.
    bytemuck::cast_slice_mut(values)
}

/// `.../images/dds/G/N.dds` -> `.../reference/dds/G/N.dds.*.png`, or a
/// `N.png` / `N.dds.png` beside the file.
fn find_reference(path: &Path) -> Option<PathBuf> {
    let file_name = path.file_name()?.to_str()?.to_owned();
    let stem = path.file_stem()?.to_str()?.to_owned();
    let dir = path.parent()?;
    for candidate in [dir.join(format!("{stem}.png")), dir.join(format!("{file_name}.png"))] {
        if candidate.is_file() {
            return Some(candidate);
        }
    }
    let text = dir.to_str()?;
    let marker = format!("{0}images{0}dds", std::path::MAIN_SEPARATOR);
    let reference_dir =
        PathBuf::from(text.replacen(&marker, &format!("{0}reference{0}dds", std::path::MAIN_SEPARATOR), 1));
    if reference_dir == dir {
        return None;
    }
    let prefix = format!("{file_name}.");
    let mut matches: Vec<PathBuf> = std::fs::read_dir(&reference_dir)
        .ok()?
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.file_name().and_then(|n| n.to_str()).is_some_and(|n| n.starts_with(&prefix) && n.ends_with(".png"))
        })
        .collect();
    matches.sort();
    matches.into_iter().next()
}

/// Compares level 0 with the reference; returns a note or the mismatch.
fn compare(file: &DdsFile, reference_path: &Path) -> Result<String, String> {
    let reference = image::open(reference_path)
        .map_err(|e| format!("cannot read the reference {}: {e}", reference_path.display()))?;
    let name = file.format_name().to_owned();
    if file.is_float() {
        return Ok(format!("not compared ({name} decodes to floats, the reference is 8-bit)"));
    }
    let mut tolerance: i32 = match file.bc_format() {
        Some(bc) if matches!(bc.family(), "BC6H" | "BC7") => 0,
        Some(_) => 1,
        None => 0,
    };
    let sixteen_bit = matches!(
        reference,
        DynamicImage::ImageLuma16(_)
            | DynamicImage::ImageLumaA16(_)
            | DynamicImage::ImageRgb16(_)
            | DynamicImage::ImageRgba16(_)
    );
    if sixteen_bit {
        tolerance = tolerance.max(1);
    }
    // Which of our channels each reference channel is compared with (None: not compared).
    let (channels, ref_channels): (&[Option<usize>], usize) = match reference.color() {
        image::ColorType::L8 | image::ColorType::L16 => (&[Some(0)], 1),
        image::ColorType::La8 | image::ColorType::La16 => (&[Some(0), Some(3)], 2),
        // Legacy A8L8 (LUMINANCE | ALPHAPIXELS) is what texconv writes for
        // R8G8_UNORM, and image-rs shows it so: (l, a, 0). We decode what the
        // header says, luminance with alpha, (l, l, l, a): compare l and a.
        image::ColorType::Rgb8 | image::ColorType::Rgb16 if name.starts_with("A8L8") => (&[Some(0), Some(3), None], 3),
        image::ColorType::Rgb8 | image::ColorType::Rgb16 | image::ColorType::Rgb32F => {
            (&[Some(0), Some(1), Some(2)], 3)
        }
        _ => (&[Some(0), Some(1), Some(2), Some(3)], 4),
    };
    let (ref_width, ref_height) = (reference.width(), reference.height());
    let reference: Vec<u16> = match ref_channels {
        1 => reference.to_luma16().into_raw(),
        2 => reference.to_luma_alpha16().into_raw(),
        3 => reference.to_rgb16().into_raw(),
        _ => reference.to_rgba16().into_raw(),
    };
    let to8 = |v: u16| i32::from(((u32::from(v) + 128) / 257) as u16);

    // Our level 0, as one RGBA8 image (cube maps: the 4 x 3 cross).
    let (ours, width, height, cells) = level0_image(file)?;
    if (width, height) != (ref_width, ref_height) {
        return Err(format!("level 0 is {width} x {height}, the reference {ref_width} x {ref_height}"));
    }
    let mut worst = 0;
    let mut differing = 0u64;
    let mut first = None;
    for y in 0..height {
        for x in 0..width {
            if !cells(x, y) {
                continue;
            }
            let i = (y * width + x) as usize;
            for (k, c) in channels.iter().enumerate() {
                let Some(c) = *c else { continue };
                let theirs = to8(reference[i * ref_channels + k]);
                let mine = i32::from(ours[i * 4 + c]);
                let diff = (theirs - mine).abs();
                if diff > tolerance {
                    differing += 1;
                    first.get_or_insert((x, y, c, mine, theirs));
                }
                worst = worst.max(diff);
            }
        }
    }
    if let Some((x, y, c, mine, theirs)) = first {
        return Err(format!(
            "{name}: {differing} channel values differ by more than {tolerance}/255 (worst {worst}); first at ({x}, {y}) channel {c}: ours {mine}, reference {theirs}"
        ));
    }
    Ok(format!("matches the reference ({name}, max difference {worst}/255, tolerance {tolerance})"))
}

type Cells = Box<dyn Fn(u32, u32) -> bool>;

fn level0_image(file: &DdsFile) -> Result<(Vec<u8>, u32, u32, Cells), String> {
    let rgba = |face: u32| -> Result<(Vec<u8>, u32, u32), String> {
        let image = file.decode(0, face, 0, 0).map_err(|e| e.to_string())?;
        match image.pixels {
            DecodedPixels::Rgba8 { pixels, .. } => Ok((pixels, image.width, image.height)),
            DecodedPixels::RgbaF32 { .. } => Err("floats".into()),
        }
    };
    if !file.is_cube() || file.faces() != 6 {
        let (pixels, w, h) = rgba(0)?;
        return Ok((pixels, w, h, Box::new(|_, _| true)));
    }
    // The dds crate's cross: row 0 +Y at column 1; row 1 -X +Z +X -Z; row 2 -Y at column 1.
    let (size, _, _) = file.mip_size(0);
    let (width, height) = (size * 4, size * 3);
    let mut cross = vec![0u8; (width * height * 4) as usize];
    let places = [(0u32, 2u32, 1u32), (1, 0, 1), (2, 1, 0), (3, 1, 2), (4, 1, 1), (5, 3, 1)];
    for (face, cx, cy) in places {
        let (pixels, w, _) = rgba(face)?;
        for y in 0..size {
            for x in 0..size {
                let src = ((y * w + x) * 4) as usize;
                let dst = (((cy * size + y) * width + cx * size + x) * 4) as usize;
                cross[dst..dst + 4].copy_from_slice(&pixels[src..src + 4]);
            }
        }
    }
    let cells = move |x: u32, y: u32| {
        let (cx, cy) = (x / size, y / size);
        places.iter().any(|&(_, px, py)| (px, py) == (cx, cy))
    };
    Ok((cross, width, height, Box::new(cells)))
}
