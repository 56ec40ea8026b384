//! Reader checks on formats the writer does not make, in files built with the
//! dds crate's header writer: legacy luminance / alpha / 16-bit masks, R and
//! RG formats, and float formats.

mod common;

use common::{rgba8, with_header};
use texel_core::dds::{DdsFile, DdsLimits, DecodedPixels, DxgiFormat};

#[test]
fn luminance_and_alpha_formats_map_channels_as_documented() {
    use dds::header::{Dx9Header, Dx9PixelFormat, Header, MaskPixelFormat, PixelFormatFlags, RgbBitCount};
    let mask = |flags, bits, r, a| {
        Dx9PixelFormat::Mask(MaskPixelFormat {
            flags,
            rgb_bit_count: bits,
            r_bit_mask: r,
            g_bit_mask: 0,
            b_bit_mask: 0,
            a_bit_mask: a,
        })
    };
    let decode = |pf: Dx9PixelFormat, data: &[u8]| {
        let file =
            DdsFile::parse(&with_header(&Header::Dx9(Dx9Header::new_image(2, 1, pf)), data), &DdsLimits::default())
                .expect("parses");
        (file.format_name().to_owned(), file.dxgi_format(), rgba8(&file, 0, 0, 0).0)
    };
    let (name, dxgi, pixels) = decode(mask(PixelFormatFlags::LUMINANCE, RgbBitCount::Count8, 0xFF, 0), &[10, 250]);
    assert_eq!(
        (name.as_str(), dxgi, pixels),
        ("L8 (legacy)", DxgiFormat::UNKNOWN, vec![10, 10, 10, 255, 250, 250, 250, 255])
    );
    let (name, _, pixels) =
        decode(mask(PixelFormatFlags::LUMINANCE_ALPHA, RgbBitCount::Count16, 0xFF, 0xFF00), &[10, 20, 30, 40]);
    assert_eq!((name.as_str(), pixels), ("A8L8 (legacy)", vec![10, 10, 10, 20, 30, 30, 30, 40]));
    let (name, dxgi, pixels) = decode(mask(PixelFormatFlags::ALPHA, RgbBitCount::Count8, 0, 0xFF), &[7, 9]);
    assert_eq!((name.as_str(), dxgi, pixels), ("A8_UNORM", DxgiFormat::A8_UNORM, vec![0, 0, 0, 7, 0, 0, 0, 9]));
    // X1R5G5B5 is not in the dds crate's table: decoded by our mask decoder.
    let x1r5g5b5 = Dx9PixelFormat::Mask(MaskPixelFormat {
        flags: PixelFormatFlags::RGB,
        rgb_bit_count: RgbBitCount::Count16,
        r_bit_mask: 0x7C00,
        g_bit_mask: 0x3E0,
        b_bit_mask: 0x1F,
        a_bit_mask: 0,
    });
    let (name, _, pixels) = decode(x1r5g5b5, &[0x1F, 0x7C, 0xE0, 0x03]);
    assert_eq!((name.as_str(), pixels), ("X1R5G5B5 (legacy)", vec![255, 0, 255, 255, 0, 255, 0, 255]));
}

#[test]
fn r_and_rg_formats_read_like_d3d() {
    use dds::header::{Dx10Header, DxgiFormat as D, Header};
    let decode = |format, data: &[u8]| {
        let bytes = with_header(&Header::Dx10(Dx10Header::new_image(1, 1, format)), data);
        rgba8(&DdsFile::parse(&bytes, &DdsLimits::default()).expect("parses"), 0, 0, 0).0
    };
    assert_eq!(decode(D::R8_UNORM, &[77]), vec![77, 0, 0, 255]);
    assert_eq!(decode(D::R8G8_UNORM, &[77, 88]), vec![77, 88, 0, 255]);
    assert_eq!(decode(D::A8_UNORM, &[66]), vec![0, 0, 0, 66]);
    assert_eq!(decode(D::R8_SNORM, &[0]), vec![128, 128, 128, 255], "signed zero shows as mid grey");
    assert_eq!(decode(D::B8G8R8X8_UNORM, &[1, 2, 3, 4]), vec![3, 2, 1, 255]);
}

#[test]
fn float_formats_decode_to_f32() {
    use dds::header::{Dx10Header, DxgiFormat as D, Header};
    let bytes = with_header(
        &Header::Dx10(Dx10Header::new_image(1, 1, D::R32G32B32A32_FLOAT)),
        &[2.5f32, -1.0, 0.25, 1.0].iter().flat_map(|v| v.to_le_bytes()).collect::<Vec<u8>>(),
    );
    let file = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parses");
    assert!(file.is_float());
    let image = file.decode(0, 0, 0, 0).expect("decodes");
    assert_eq!(image.pixels, DecodedPixels::RgbaF32 { pixels: vec![2.5, -1.0, 0.25, 1.0] });
    assert_eq!(image.to_rgba_image(0.0).expect("preview").pixels, vec![255, 0, 137, 255]);
    let bytes = with_header(&Header::Dx10(Dx10Header::new_image(1, 1, D::R32_FLOAT)), &3.0f32.to_le_bytes());
    let image = DdsFile::parse(&bytes, &DdsLimits::default()).expect("parses").decode(0, 0, 0, 0).expect("decodes");
    assert_eq!(image.pixels, DecodedPixels::RgbaF32 { pixels: vec![3.0, 0.0, 0.0, 1.0] });
}
