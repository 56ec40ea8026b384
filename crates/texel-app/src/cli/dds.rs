//! `texel dds info | decode | encode`: the lecture's "texconv" step and a
//! look inside any DDS file, from the command line. Bad input ends with a
//! one-line error and exit status 1 (the caller prints `error: ...`).

use anyhow::{Context, anyhow, bail};
use clap::Subcommand;
use std::path::{Path, PathBuf};
use texel_core::RgbaImage;
use texel_core::dds::{
    CUBE_FACE_NAMES, DdsFile, DdsInfo, DdsLimits, EncodeFormat, EncodeOptions, EncodeQuality, HeaderKind, encode_dds,
};

#[derive(Debug, clap::Args)]
pub struct DdsArgs {
    #[command(subcommand)]
    command: DdsCommand,
}

#[derive(Debug, Subcommand)]
enum DdsCommand {
    /// Print a DDS file's header table (format, size, mips, layers, bytes per level, compression ratio).
    Info {
        file: PathBuf,
        /// Print one JSON object instead of the table.
        #[arg(long)]
        json: bool,
    },
    /// Decode one surface (mip, array slice, cube face, depth slice) to a PNG file.
    Decode(DecodeArgs),
    /// Encode PNG/JPEG images to a DDS file (BC1/BC3/BC5/BC7 or RGBA8/BGRA8), like texconv.
    Encode(EncodeArgs),
}

#[derive(Debug, clap::Args)]
struct DecodeArgs {
    file: PathBuf,
    #[arg(long, default_value_t = 0)]
    mip: u32,
    /// Array layer (for cube map arrays: which cube).
    #[arg(long, default_value_t = 0)]
    layer: u32,
    /// Cube face: 0-5 or +X, -X, +Y, -Y, +Z, -Z.
    #[arg(long, default_value = "0", value_parser = parse_face, allow_hyphen_values = true)]
    face: u32,
    /// Depth slice of a volume texture.
    #[arg(long, default_value_t = 0)]
    slice: u32,
    /// HDR formats (BC6H, float): scale by 2^exposure before clamping to 8 bits.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    exposure: f32,
    #[arg(long)]
    out: PathBuf,
}

#[derive(Debug, clap::Args)]
struct EncodeArgs {
    /// One image; several make a texture array; with --cube six per cube
    /// (+X, -X, +Y, -Y, +Z, -Z), or one image holding the six faces in a
    /// horizontal (6:1) or vertical (1:6) strip.
    #[arg(required = true, num_args = 1..)]
    inputs: Vec<PathBuf>,
    /// bc1, bc3, bc5, bc7, rgba8 or bgra8 (also dxt1, dxt5, ati2).
    #[arg(long, value_parser = parse_format)]
    format: EncodeFormat,
    /// The images are sRGB colour (mips averaged in linear light, *_SRGB format; needs a DX10 header).
    #[arg(long)]
    srgb: bool,
    /// Generate the full mip chain down to 1 x 1.
    #[arg(long)]
    mips: bool,
    /// The inputs are one texture's mip levels, level 0 first, each half the
    /// size of the one before: a chain made by hand (exercise 9.2).
    #[arg(long, conflicts_with_all = ["mips", "cube"])]
    levels: bool,
    /// Write a DX10 header (chosen anyway for BC7, sRGB and arrays, which a legacy header cannot record).
    #[arg(long)]
    dx10: bool,
    /// Make a cube map.
    #[arg(long)]
    cube: bool,
    /// BC7 search effort: fast, normal or slow.
    #[arg(long, default_value = "normal", value_parser = parse_quality)]
    quality: EncodeQuality,
    #[arg(long)]
    out: PathBuf,
}

fn parse_format(text: &str) -> Result<EncodeFormat, String> {
    EncodeFormat::from_name(text).ok_or_else(|| {
        let names: Vec<&str> = EncodeFormat::ALL.iter().map(|f| f.cli_name()).collect();
        format!("`{text}` is not a format the writer knows; use one of {}", names.join(", "))
    })
}

fn parse_quality(text: &str) -> Result<EncodeQuality, String> {
    match text.to_ascii_lowercase().as_str() {
        "fast" => Ok(EncodeQuality::Fast),
        "normal" => Ok(EncodeQuality::Normal),
        "slow" => Ok(EncodeQuality::Slow),
        _ => Err(format!("`{text}` is not a quality; use fast, normal or slow")),
    }
}

fn parse_face(text: &str) -> Result<u32, String> {
    if let Ok(index) = text.parse::<u32>() {
        return Ok(index);
    }
    CUBE_FACE_NAMES
        .iter()
        .position(|name| name.eq_ignore_ascii_case(text))
        .map(|i| i as u32)
        .ok_or_else(|| format!("`{text}` is not a cube face; use 0-5 or {}", CUBE_FACE_NAMES.join(", ")))
}

pub fn run(args: &DdsArgs) -> anyhow::Result<()> {
    match &args.command {
        DdsCommand::Info { file, json } => info(file, *json),
        DdsCommand::Decode(args) => decode(args),
        DdsCommand::Encode(args) => encode(args),
    }
}

fn open(path: &Path) -> anyhow::Result<DdsFile> {
    let bytes = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
    DdsFile::parse_owned(bytes, &DdsLimits::default())
        .with_context(|| format!("{} is not a usable DDS file", path.display()))
}

fn info(path: &Path, json: bool) -> anyhow::Result<()> {
    let file = open(path)?;
    let info = file.info();
    if json {
        println!("{}", serde_json::to_string_pretty(&info)?);
    } else {
        print!("{}", info_table(path, &info, &file));
    }
    Ok(())
}

/// The header table, as the viewer's panel shows it.
fn info_table(path: &Path, info: &DdsInfo, file: &DdsFile) -> String {
    let mut out = String::new();
    let mut row = |name: &str, value: String| out.push_str(&format!("{name:<18}{value}\n"));
    row("file", path.display().to_string());
    let dxgi = if info.dxgi_format == 0 { "no DXGI twin".to_owned() } else { format!("DXGI {}", info.dxgi_format) };
    row("format", format!("{} ({dxgi})", info.format));
    row(
        "header",
        match &info.legacy_fourcc {
            Some(four_cc) => format!("{} (FourCC {four_cc})", info.header),
            None => info.header.to_owned(),
        },
    );
    row("dimension", info.dimension.to_owned());
    let depth = if info.is_volume { format!(" x {}", info.depth) } else { String::new() };
    row("size", format!("{} x {}{depth}", info.width, info.height));
    row("mip levels", info.mip_levels.to_string());
    row("array size", info.array_size.to_string());
    if info.is_cube {
        row("cube faces", info.faces.to_string());
    }
    let mut flags = Vec::new();
    for (on, name) in [
        (info.is_srgb, "sRGB"),
        (info.is_block_compressed, "block-compressed"),
        (info.is_float, "HDR float"),
        (info.is_snorm, "signed"),
        (info.is_cube, "cube map"),
        (info.is_volume, "volume"),
    ] {
        if on {
            flags.push(name);
        }
    }
    row("flags", if flags.is_empty() { "none".to_owned() } else { flags.join(", ") });
    row("total bytes", format!("{} (+ {} trailing)", info.total_bytes, info.trailing_bytes));
    row("compression", format!("{:.2} : 1 against RGBA8", info.compression_ratio));
    row("decodes to", info.decodes_to.to_owned());
    out.push_str("level  size                bytes\n");
    for (level, bytes) in info.bytes_per_level.iter().enumerate() {
        let (w, h, d) = file.mip_size(level as u32);
        let size = if info.is_volume { format!("{w} x {h} x {d}") } else { format!("{w} x {h}") };
        out.push_str(&format!("{level:>5}  {size:<18}  {bytes}\n"));
    }
    out
}

fn decode(args: &DecodeArgs) -> anyhow::Result<()> {
    if !args.exposure.is_finite() {
        bail!("the exposure must be a finite number of stops");
    }
    let file = open(&args.file)?;
    let decoded = file.decode(args.layer, args.face, args.mip, args.slice)?;
    let image = decoded.to_rgba_image(args.exposure)?;
    image::save_buffer(&args.out, &image.pixels, image.width, image.height, image::ExtendedColorType::Rgba8)
        .with_context(|| format!("cannot write {}", args.out.display()))?;
    println!(
        "wrote {} ({} x {}, mip {} of {}, {})",
        args.out.display(),
        image.width,
        image.height,
        args.mip,
        file.mip_levels(),
        file.format_name()
    );
    Ok(())
}

fn load_image(path: &Path) -> anyhow::Result<RgbaImage> {
    let image = image::open(path).with_context(|| format!("cannot read the image {}", path.display()))?.to_rgba8();
    Ok(RgbaImage::from_pixels(image.width(), image.height(), image.into_raw())?)
}

/// Cuts a 6:1 or 1:6 strip into six square faces.
fn split_strip(strip: &RgbaImage, path: &Path) -> anyhow::Result<Vec<RgbaImage>> {
    let (w, h) = (strip.width, strip.height);
    let (side, horizontal) = if w == h * 6 {
        (h, true)
    } else if h == w * 6 {
        (w, false)
    } else {
        bail!(
            "{} is {w} x {h}: a cube map from one image needs the six faces side by side (6:1) or stacked (1:6)",
            path.display()
        );
    };
    let mut faces = Vec::with_capacity(6);
    for face in 0..6 {
        let mut image = RgbaImage::new(side, side)?;
        for y in 0..side {
            for x in 0..side {
                let (sx, sy) = if horizontal { (face * side + x, y) } else { (x, face * side + y) };
                image.put(x, y, strip.get(sx, sy));
            }
        }
        faces.push(image);
    }
    Ok(faces)
}

/// The header to write and, when it is not the one asked for, why.
fn choose_header(args: &EncodeArgs, elements: usize) -> (HeaderKind, Option<&'static str>) {
    if args.dx10 {
        return (HeaderKind::Dx10, None);
    }
    let per_texture = if args.cube { 6 } else { 1 };
    let reason = if args.format == EncodeFormat::Bc7 {
        Some("BC7 has no legacy FourCC")
    } else if args.srgb {
        Some("a legacy header cannot record sRGB")
    } else if elements > per_texture {
        Some("a legacy header holds one texture, not an array")
    } else {
        None
    };
    match reason {
        Some(reason) => (HeaderKind::Dx10, Some(reason)),
        None => (HeaderKind::Legacy, None),
    }
}

fn encode(args: &EncodeArgs) -> anyhow::Result<()> {
    let mut images = Vec::with_capacity(args.inputs.len());
    for path in &args.inputs {
        images.push(load_image(path)?);
    }
    if args.cube && images.len() == 1 {
        let strip = images.remove(0);
        images = split_strip(&strip, &args.inputs[0])?;
    }
    let (header, why) = choose_header(args, if args.levels { 1 } else { images.len() });
    let options = EncodeOptions {
        format: args.format,
        srgb: args.srgb,
        mips: args.mips,
        header,
        cube: args.cube,
        quality: args.quality,
    };
    let bytes =
        if args.levels { texel_core::dds::write_dds(&[images], &options) } else { encode_dds(&images, &options) }
            .map_err(|e| anyhow!("cannot encode: {e}"))?;
    std::fs::write(&args.out, &bytes).with_context(|| format!("cannot write {}", args.out.display()))?;
    // Read back what we wrote: the summary is the reader's view of the file.
    let written = DdsFile::parse(&bytes, &DdsLimits::default()).context("the written file does not read back")?;
    let note = why.map(|why| format!("; DX10 header because {why}")).unwrap_or_default();
    println!(
        "wrote {} ({}, {} x {}, {} mip levels, {} bytes{note})",
        args.out.display(),
        written.format_name(),
        written.width(),
        written.height(),
        written.mip_levels(),
        bytes.len()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Debug, Parser)]
    struct TestCli {
        #[command(subcommand)]
        dds: DdsCommand,
    }

    fn parse(argv: &[&str]) -> Result<DdsCommand, clap::Error> {
        TestCli::try_parse_from(std::iter::once("dds").chain(argv.iter().copied())).map(|cli| cli.dds)
    }

    fn temp_dir(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("texel-cli-dds-unit-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        dir
    }

    #[test]
    fn parses_the_three_subcommands() {
        match parse(&["info", "a.dds", "--json"]).expect("info") {
            DdsCommand::Info { file, json } => {
                assert_eq!((file, json), (PathBuf::from("a.dds"), true))
            }
            other => panic!("{other:?}"),
        }
        match parse(&[
            "decode",
            "a.dds",
            "--mip",
            "2",
            "--layer",
            "1",
            "--face",
            "-Z",
            "--slice",
            "3",
            "--exposure",
            "-1.5",
            "--out",
            "l.png",
        ])
        .expect("decode")
        {
            DdsCommand::Decode(args) => {
                assert_eq!((args.mip, args.layer, args.face, args.slice), (2, 1, 5, 3));
                assert_eq!(args.exposure, -1.5);
                assert_eq!(args.out, PathBuf::from("l.png"));
            }
            other => panic!("{other:?}"),
        }
        match parse(&["encode", "in.png", "--format", "BC7", "--srgb", "--mips", "--out", "o.dds"]).expect("encode") {
            DdsCommand::Encode(args) => {
                assert_eq!(args.format, EncodeFormat::Bc7);
                assert!(args.srgb && args.mips && !args.dx10 && !args.cube);
                assert_eq!(args.quality, EncodeQuality::Normal);
                assert_eq!(choose_header(&args, 1), (HeaderKind::Dx10, Some("BC7 has no legacy FourCC")));
            }
            other => panic!("{other:?}"),
        }
        match parse(&["encode", "in.png", "--format", "dxt1", "--out", "o.dds"]).expect("encode") {
            DdsCommand::Encode(args) => {
                assert_eq!(choose_header(&args, 1), (HeaderKind::Legacy, None))
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn bad_arguments_are_refused_with_a_reason() {
        let err = parse(&["encode", "in.png", "--format", "bc9", "--out", "o.dds"]).expect_err("bad format");
        assert!(err.to_string().contains("`bc9` is not a format the writer knows"), "{err}");
        let err = parse(&["decode", "a.dds", "--face", "up", "--out", "x.png"]).expect_err("bad face");
        assert!(err.to_string().contains("`up` is not a cube face"), "{err}");
        assert!(parse(&["decode", "a.dds"]).is_err(), "--out is required");
        assert!(parse(&["decode", "a.dds", "--mip", "-1", "--out", "x.png"]).is_err());
        assert!(parse(&["encode", "--format", "bc1", "--out", "o.dds"]).is_err(), "an input is required");
        assert_eq!(parse_face("+y"), Ok(2));
        assert_eq!(parse_quality("Slow"), Ok(EncodeQuality::Slow));
    }

    #[test]
    fn bad_files_give_one_line_errors() {
        let dir = temp_dir("errors");
        let missing = dir.join("missing.dds");
        let err = info(&missing, false).expect_err("missing");
        let text = format!("{err:#}");
        assert!(text.starts_with("cannot read ") && text.contains("missing.dds"), "{text}");
        assert!(!text.contains('\n'), "{text}");

        let png = dir.join("not.dds");
        std::fs::write(&png, b"\x89PNG\r\n\x1a\nrest").expect("write");
        let text = format!("{:#}", info(&png, true).expect_err("not dds"));
        assert!(text.contains("is not a usable DDS file: not a DDS file"), "{text}");

        let image = RgbaImage::from_pixels(8, 8, vec![200; 256]).expect("image");
        let options = EncodeOptions {
            format: EncodeFormat::Bc1,
            mips: true,
            srgb: false,
            header: HeaderKind::Legacy,
            ..Default::default()
        };
        let bytes = encode_dds(&[image], &options).expect("encode");
        let good = dir.join("good.dds");
        std::fs::write(&good, &bytes).expect("write");
        let args = DecodeArgs {
            file: good.clone(),
            mip: 9,
            layer: 0,
            face: 0,
            slice: 0,
            exposure: 0.0,
            out: dir.join("x.png"),
        };
        let text = format!("{:#}", decode(&args).expect_err("mip out of range"));
        assert_eq!(text, "there is no mip level 9: this file has 4");

        let truncated = dir.join("truncated.dds");
        std::fs::write(&truncated, &bytes[..bytes.len() - 4]).expect("write");
        let text = format!("{:#}", info(&truncated, false).expect_err("truncated"));
        assert!(text.contains("BC1_UNORM data is truncated"), "{text}");
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn the_table_names_every_level() {
        let image = RgbaImage::from_pixels(8, 4, vec![90; 128]).expect("image");
        let options = EncodeOptions { format: EncodeFormat::Rgba8, mips: true, srgb: true, ..Default::default() };
        let bytes = encode_dds(&[image], &options).expect("encode");
        let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parse");
        let table = info_table(Path::new("x.dds"), &file.info(), &file);
        assert!(table.contains("R8G8B8A8_UNORM_SRGB (DXGI 29)"), "{table}");
        assert!(table.contains("8 x 4"), "{table}");
        assert!(table.contains("    3  1 x 1"), "{table}");
        assert!(table.contains("1.00 : 1 against RGBA8"), "{table}");
    }

    #[test]
    fn strips_become_six_faces() {
        let mut strip = RgbaImage::new(12, 2).expect("strip");
        for x in 0..12 {
            for y in 0..2 {
                strip.put(x, y, [(x / 2) as u8, 0, 0, 255]);
            }
        }
        let faces = split_strip(&strip, Path::new("s.png")).expect("faces");
        assert_eq!(faces.len(), 6);
        assert!(faces.iter().enumerate().all(|(i, f)| f.width == 2 && f.get(1, 1)[0] == i as u8));
        assert!(split_strip(&RgbaImage::new(5, 2).expect("img"), Path::new("s.png")).is_err());
    }
}
