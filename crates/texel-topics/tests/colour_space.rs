//! The colour space switch: as the book, a lit texel is the stored byte
//! times the light (no sRGB curve anywhere); sRGB-correct decodes it first
//! and encodes the result. A DDS file is read as its format says, a PNG
//! follows the scene's colour space, and the split view shows both.

use texel_core::dds::{EncodeFormat, EncodeOptions, EncodeQuality, HeaderKind, encode_dds};
use texel_core::image::srgb;
use texel_render::GpuContext;
use texel_render::scene::{FrameInfo, Scene, assign, render_to_image};
use texel_topics::registry;

const SIZE: (u32, u32) = (160, 90);
/// A grey texel of 128 (0.502 as UNORM, 0.216 decoded as sRGB).
const GREY: u8 = 128;

fn gpu() -> GpuContext {
    texel_render::testing::gpu("the colour-space test")
}

/// The Crate lit by a 0.6 ambient light only (no directional light, so no
/// specular): every lit pixel is 0.6 x the texel.
fn crate_under_ambient(gpu: &GpuContext, colour_space: &str, file: (&str, Vec<u8>)) -> Box<dyn Scene> {
    let mut scene = (registry::find("crate").expect("crate").create)(gpu).expect("scene");
    scene.open_file(gpu, file.0, file.1).expect("the file opens");
    assign(
        scene.as_mut(),
        &["light_strengths=[0,0,0]", "ambient_light=[0.6,0.6,0.6,1]", &format!("colour_space={colour_space}")],
    )
    .expect("state");
    scene
}

fn centre_and_corner(gpu: &GpuContext, scene: &mut dyn Scene) -> ([u8; 4], [u8; 4]) {
    let image = render_to_image(gpu, scene, SIZE.0, SIZE.1, FrameInfo::default()).expect("render");
    (image.get(SIZE.0 / 2, SIZE.1 / 2), image.get(0, 0))
}

fn grey_png() -> Vec<u8> {
    let mut bytes = Vec::new();
    let image = image::RgbaImage::from_pixel(8, 8, image::Rgba([GREY, GREY, GREY, 255]));
    image.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png).expect("PNG");
    bytes
}

fn grey_dds(srgb: bool) -> Vec<u8> {
    let image = texel_core::RgbaImage::from_pixels(8, 8, [GREY, GREY, GREY, 255].repeat(64)).expect("image");
    let options = EncodeOptions {
        format: EncodeFormat::Rgba8,
        srgb,
        mips: false,
        header: HeaderKind::Dx10,
        cube: false,
        quality: EncodeQuality::Normal,
    };
    encode_dds(&[image], &options).expect("DDS")
}

fn close(actual: [u8; 4], expected: u8, what: &str) {
    for channel in &actual[..3] {
        assert!(channel.abs_diff(expected) <= 1, "{what}: {actual:?}, expected {expected} within 1/255");
    }
}

/// The byte the book's arithmetic gives: light x stored value, stored as is.
fn book_byte(light: f32, texel: f32) -> u8 {
    (light * texel * 255.0).round() as u8
}

#[test]
fn as_the_book_lighting_multiplies_the_stored_bytes() {
    let gpu = gpu();
    let unorm = f32::from(GREY) / 255.0;
    let decoded = srgb::byte_to_linear(GREY);
    // A PNG has no format: as the book it is R8G8B8A8_UNORM, sRGB-correct it is _SRGB.
    let (centre, corner) =
        centre_and_corner(&gpu, crate_under_ambient(&gpu, "book", ("grey.png", grey_png())).as_mut());
    close(centre, book_byte(0.6, unorm), "book, PNG: 0.6 x 0.502 = 0.30");
    assert_eq!(corner, [176, 196, 222, 255], "the clear colour is LightSteelBlue's bytes in both");
    let (centre, corner) =
        centre_and_corner(&gpu, crate_under_ambient(&gpu, "srgb_correct", ("grey.png", grey_png())).as_mut());
    close(centre, srgb::linear_to_byte(0.6 * decoded), "sRGB-correct, PNG: encode(0.6 x 0.216) = 0.39");
    assert_eq!(corner, [176, 196, 222, 255]);
    // A UNORM DDS is never decoded as sRGB, whatever the colour space...
    let (centre, _) =
        centre_and_corner(&gpu, crate_under_ambient(&gpu, "srgb_correct", ("grey.dds", grey_dds(false))).as_mut());
    close(centre, srgb::linear_to_byte(0.6 * unorm), "sRGB-correct, UNORM DDS: read as 0.502");
    // ...and an _SRGB one is decoded even as the book (D3D12 would do the same with an _SRGB SRV).
    let (centre, _) = centre_and_corner(&gpu, crate_under_ambient(&gpu, "book", ("grey.dds", grey_dds(true))).as_mut());
    close(centre, book_byte(0.6, decoded), "book, _SRGB DDS: 0.6 x 0.216 stored as is");
}

#[test]
fn the_split_view_is_the_book_on_the_left_and_srgb_correct_on_the_right() {
    let gpu = gpu();
    let mut book = crate_under_ambient(&gpu, "book", ("grey.png", grey_png()));
    let mut srgb_correct = crate_under_ambient(&gpu, "srgb_correct", ("grey.png", grey_png()));
    let mut split = crate_under_ambient(&gpu, "book", ("grey.png", grey_png()));
    assign(split.as_mut(), &["split_view=true"]).expect("split");
    let frame = FrameInfo::default();
    let book = render_to_image(&gpu, book.as_mut(), SIZE.0, SIZE.1, frame).expect("render");
    let srgb_correct = render_to_image(&gpu, srgb_correct.as_mut(), SIZE.0, SIZE.1, frame).expect("render");
    let split_image = render_to_image(&gpu, split.as_mut(), SIZE.0, SIZE.1, frame).expect("render");
    for y in 0..SIZE.1 {
        assert_eq!(split_image.get(SIZE.0 / 2 - 4, y), book.get(SIZE.0 / 2 - 4, y), "left of the middle is the book's");
        assert_eq!(split_image.get(SIZE.0 / 2 + 4, y), srgb_correct.get(SIZE.0 / 2 + 4, y), "right is sRGB-correct");
    }
    let labels = split.overlay_labels(SIZE.0, SIZE.1, texel_core::lecture::catalogue::EN.book);
    let words: Vec<&str> = labels.iter().map(|label| label.text.as_str()).collect();
    assert_eq!(words, ["As the book (UNORM)", "sRGB-correct (_SRGB)"], "the halves are named");
    let korean = split.overlay_labels(SIZE.0, SIZE.1, texel_core::lecture::catalogue::KO.book);
    let words: Vec<&str> = korean.iter().map(|label| label.text.as_str()).collect();
    assert_eq!(words, ["교재대로 (UNORM)", "sRGB를 올바르게 처리 (_SRGB)"], "in the words passed");
    assert!(split.caps().overlay().is_none(), "the crate has no labels of its own");
}

#[test]
fn mip_levels_follow_the_switch_and_the_code_path_says_so() {
    let gpu = gpu();
    let mut scene = (registry::find("shapes").expect("shapes").create)(&gpu).expect("scene");
    let facts = scene.caps().code().and_then(|code| code.code_facts()).expect("a texture").texture;
    assert_eq!((facts.mip_levels, facts.dxgi_format.as_str()), (1, "R8G8B8A8_UNORM"), "bricks0 as the book's file");
    assign(scene.as_mut(), &["mip_levels.bricks0=full", "colour_space=srgb_correct"]).expect("state");
    let facts = scene.caps().code().and_then(|code| code.code_facts()).expect("a texture").texture;
    assert_eq!((facts.mip_levels, facts.dxgi_format.as_str()), (9, "R8G8B8A8_UNORM_SRGB"));
}

#[test]
fn the_normal_map_sky_is_a_cube_texture_uploaded_from_dds() {
    let gpu = gpu();
    let scene = texel_topics::ch19::normal_map::scene::NormalMapScene::new(&gpu).expect("scene");
    let (descriptions, is_cube) = scene.sky_cubes();
    assert!(is_cube, "{descriptions:?}");
    assert!(descriptions[0].starts_with("R8G8B8A8_UNORM Cube"), "{descriptions:?}");
    assert!(descriptions[1].starts_with("R8G8B8A8_UNORM_SRGB Cube"), "{descriptions:?}");
    let items = scene.drawn_items();
    assert_eq!(items.len(), 23, "the book's layout by default");
}
