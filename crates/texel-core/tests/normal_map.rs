//! Normal-map texels, normals from height fields, renormalised mips and the
//! gloss mask (docs/ARCHITECTURE.md, "Colour space, materials and mips").

use glam::{Vec2, Vec3};
use texel_core::image::{RgbaImage, srgb};
use texel_core::mip::{ColorSpace, MipChain};
use texel_core::normal_map::{
    self, NormalMapError, decode, decode_channel, decode_two_channel, encode, encode_channel, encode_texel, flip_green,
    flip_green_texel, from_height, mip_chain, reconstruct_z,
};
use texel_core::procedural::{self, bricks_normal_map, tile_normal_map};
use texel_core::tangent::{bitangent, tangent_to_world};

/// Unit vectors spread over the whole sphere (a Fibonacci lattice).
fn unit_vectors(count: usize) -> impl Iterator<Item = Vec3> {
    let golden = std::f32::consts::PI * (3.0 - 5.0f32.sqrt());
    (0..count).map(move |i| {
        let z = 1.0 - 2.0 * (i as f32 + 0.5) / count as f32;
        let r = (1.0 - z * z).sqrt();
        let (s, c) = (i as f32 * golden).sin_cos();
        Vec3::new(r * c, r * s, z)
    })
}

#[test]
fn texels_round_trip_through_the_lectures_encoding() {
    // Every stored byte decodes and re-encodes to itself.
    for byte in 0..=255u8 {
        assert_eq!(encode_channel(decode_channel(byte)), byte);
    }
    assert_eq!((decode_channel(0), decode_channel(255)), (-1.0, 1.0));
    // Every vector comes back within half a step (1/255) per component, well inside 2/255.
    let mut worst = 0.0f32;
    for n in unit_vectors(5000) {
        let back = decode(encode(n));
        worst = worst.max((back - n).abs().max_element());
    }
    assert!(worst <= 1.0 / 255.0 + 1e-6, "worst component error {worst}");
    // The texel helpers agree, and out-of-range or NaN input still encodes.
    assert_eq!(encode_texel(Vec3::Z, 1.0), [128, 128, 255, 255]);
    assert_eq!(encode(Vec3::new(-3.0, f32::NAN, 2.0)), [0, 128, 255]);
    assert_eq!(encode_texel(Vec3::Z, f32::NAN)[3], 0);
}

#[test]
fn a_flat_height_field_is_128_128_255() {
    for wrap in [true, false] {
        let normals = from_height(&[0.3; 12 * 7], 12, 7, 50.0, wrap).expect("valid field");
        assert!(normals.iter().all(|&n| n == Vec3::Z));
        let image = normal_map::encode_image(&normals, &[1.0; 12 * 7], 12, 7).expect("sizes agree");
        assert!(image.pixels.chunks_exact(4).all(|t| t == [128, 128, 255, 255]));
    }
}

/// A round bump centred on texel (16, 16) of a 33 x 33 field.
fn bump() -> Vec<f32> {
    let mut heights = Vec::new();
    for y in 0..33 {
        for x in 0..33 {
            let d2 = ((x as f32 - 16.0).powi(2) + (y as f32 - 16.0).powi(2)) / 36.0;
            heights.push((-d2).exp());
        }
    }
    heights
}

#[test]
fn a_bumps_normals_point_away_from_its_centre_in_u_and_v() {
    let normals = from_height(&bump(), 33, 33, 4.0, false).expect("valid field");
    let at = |x: usize, y: usize| normals[y * 33 + x];
    let image = normal_map::encode_image(&normals, &vec![1.0; 33 * 33], 33, 33).expect("sizes");
    // Right of the centre (+u): +x, red above 128; left: below.
    assert!(at(21, 16).x > 0.3 && at(21, 16).y.abs() < 1e-6 && image.get(21, 16)[0] > 128);
    assert!(at(11, 16).x < -0.3 && image.get(11, 16)[0] < 128);
    // Below the centre (larger row, +v): +y, green above 128 (DirectX, "green down").
    assert!(at(16, 21).y > 0.3 && at(16, 21).x.abs() < 1e-6 && image.get(16, 21)[1] > 128);
    assert!(at(16, 11).y < -0.3 && image.get(16, 11)[1] < 128);
    // The top stays level.
    assert_eq!(at(16, 16), Vec3::Z);

    // In the world: on the book's grid (N = +y, T = +x along u, v towards -z)
    // the lecture's B = N x T turns every tangent-space normal into one that
    // leans away from where the bump's centre lies on the grid.
    let (n, t) = (Vec3::Y, Vec3::X);
    let b = bitangent(n, t);
    // Texel (x, y) of the map lies at uv = (x, y) / 32, on a 1 x 1 grid at (u - 0.5, 0, 0.5 - v).
    let world = |x: usize, y: usize| Vec3::new(x as f32 / 32.0 - 0.5, 0.0, 0.5 - y as f32 / 32.0);
    let centre = world(16, 16);
    for (x, y) in [(21, 16), (11, 16), (16, 21), (16, 11), (20, 20), (12, 13), (19, 12)] {
        let normal = tangent_to_world(at(x, y), t, b, n);
        let away = world(x, y) - centre;
        assert!(normal.dot(away) > 0.0, "texel ({x}, {y}): world normal {normal} leans towards the centre");
        // Only the horizontal part leans; the normal still points up out of the grid.
        assert!(normal.y > 0.5);
    }
}

#[test]
fn flipping_green_inverts_y_only() {
    let mut image = bricks_normal_map(32).expect("map");
    let original = image.clone();
    flip_green(&mut image);
    for (before, after) in original.pixels.chunks_exact(4).zip(image.pixels.chunks_exact(4)) {
        let (b, a) = (decode([before[0], before[1], before[2]]), decode([after[0], after[1], after[2]]));
        assert_eq!((a.x, a.z), (b.x, b.z));
        assert!((a.y + b.y).abs() < 1e-6, "{} vs {}", a.y, b.y);
        assert_eq!((after[0], after[2], after[3]), (before[0], before[2], before[3]));
        assert_eq!(
            flip_green_texel([before[0], before[1], before[2], before[3]]),
            [after[0], after[1], after[2], after[3]]
        );
    }
    flip_green(&mut image);
    assert_eq!(image, original);
}

#[test]
fn z_is_reconstructed_from_x_and_y() {
    for n in unit_vectors(2000).filter(|n| n.z >= 0.0) {
        assert!((reconstruct_z(n.x, n.y) - n.z).abs() < 1e-3, "{n}");
    }
    assert_eq!(reconstruct_z(0.0, 0.0), 1.0);
    // Filtering can push x^2 + y^2 past 1: z is then 0, never NaN.
    assert_eq!(reconstruct_z(0.8, 0.8), 0.0);
    // A two-channel texel keeps x and y; z comes back (8-bit x and y are
    // coarse where z is small, so compare away from the horizon).
    for n in unit_vectors(2000).filter(|n| n.z >= 0.3) {
        let [r, g, _] = encode(n);
        let back = decode_two_channel(r, g);
        assert!((back.length() - 1.0).abs() < 1e-5 && (back - n).length() < 0.03, "{n} -> {back}");
    }
}

#[test]
fn mips_are_renormalised_while_a_plain_average_is_too_short() {
    // 256 texels: the bevels then span a few texels, as in the app's maps.
    let base = bricks_normal_map(256).expect("map");
    let chain = mip_chain(base.clone()).expect("chain");
    let sizes: Vec<_> = chain.levels.iter().map(|l| l.width).collect();
    assert_eq!(sizes, vec![256, 128, 64, 32, 16, 8, 4, 2, 1]);
    assert_eq!(chain.levels[0], base);
    for (level, image) in chain.levels.iter().enumerate() {
        for texel in image.pixels.chunks_exact(4) {
            let length = decode([texel[0], texel[1], texel[2]]).length();
            assert!((length - 1.0).abs() < 0.02, "level {level}: decoded length {length}");
        }
    }
    // Averaging the stored bytes (a data map's ordinary mips) shortens the
    // vectors wherever the bevels point different ways.
    let plain = MipChain::generate(base, ColorSpace::Linear).expect("chain");
    let shortest = |image: &RgbaImage| {
        image.pixels.chunks_exact(4).map(|t| decode([t[0], t[1], t[2]]).length()).fold(f32::INFINITY, f32::min)
    };
    let plain_shortest = plain.levels[1..4].iter().map(shortest).fold(f32::INFINITY, f32::min);
    assert!(plain_shortest < 0.95, "a plain average's shortest normal is {plain_shortest}");
    // Gloss is an ordinary average (to within rounding).
    for (level, pair) in chain.levels.windows(2).enumerate() {
        let (above, below) = (&pair[0], &pair[1]);
        let alpha = |image: &RgbaImage, x: u32, y: u32| f32::from(image.get(x, y)[3]);
        for (x, y) in [(0, 0), (below.width - 1, below.height - 1), (below.width / 2, below.height / 3)] {
            let mean = (alpha(above, 2 * x, 2 * y)
                + alpha(above, 2 * x + 1, 2 * y)
                + alpha(above, 2 * x, 2 * y + 1)
                + alpha(above, 2 * x + 1, 2 * y + 1))
                / 4.0;
            // Levels below 1 average the unrounded values, so allow a step per level.
            assert!((alpha(below, x, y) - mean).abs() <= 1.0 + level as f32, "level {}: alpha", level + 1);
        }
    }
}

#[test]
fn mip_chain_refuses_an_image_whose_fields_disagree() {
    let broken = RgbaImage { width: 4, height: 4, pixels: vec![128; 12] };
    assert!(mip_chain(broken).is_err());
    let one = RgbaImage::from_pixels(1, 1, vec![128, 128, 255, 200]).expect("1 x 1");
    assert_eq!(mip_chain(one.clone()).expect("chain").levels, vec![one]);
}

/// Mean alpha of the texels the colour map's `is_joint` picks, and of the others.
fn gloss_split(normal_map: &RgbaImage, colour: &RgbaImage, is_joint: impl Fn([u8; 4]) -> bool) -> (f32, f32, f32, f32) {
    let (mut joint, mut face) = (Vec::new(), Vec::new());
    for (n, c) in normal_map.pixels.chunks_exact(4).zip(colour.pixels.chunks_exact(4)) {
        let alpha = f32::from(n[3]) / 255.0;
        if is_joint([c[0], c[1], c[2], c[3]]) { joint.push(alpha) } else { face.push(alpha) }
    }
    let mean = |v: &[f32]| v.iter().sum::<f32>() / v.len().max(1) as f32;
    let max = joint.iter().copied().fold(0.0, f32::max);
    let min = face.iter().copied().fold(1.0, f32::min);
    assert!(!joint.is_empty() && !face.is_empty());
    (mean(&joint), mean(&face), max, min)
}

#[test]
fn gloss_is_low_in_mortar_and_grout_and_high_on_bricks_and_tiles() {
    // The colour maps say where the joints are: grey mortar between red bricks,
    // flat 0.25 grout between cream tiles. The normal maps must agree texel for texel.
    let size = 128;
    let bricks = procedural::bricks(size).expect("colour");
    let (mortar, brick, mortar_max, brick_min) = gloss_split(&bricks_normal_map(size).expect("map"), &bricks, |c| {
        c[0].abs_diff(c[1]) < 12 && c[1].abs_diff(c[2]) < 12
    });
    assert!(mortar < 0.3 && brick > 0.6, "mortar {mortar}, brick {brick}");
    assert!(mortar_max < brick_min, "every mortar texel is duller than every brick texel");

    let tiles = procedural::tile(size).expect("colour");
    let grout_byte = srgb::linear_to_byte(0.25);
    let (grout, tile, grout_max, tile_min) =
        gloss_split(&tile_normal_map(size).expect("map"), &tiles, |c| c[..3] == [grout_byte; 3]);
    assert!(grout < 0.2 && tile > 0.85, "grout {grout}, tile {tile}");
    assert!(grout_max < tile_min);
}

#[test]
fn joints_are_grooves_and_faces_are_mostly_flat() {
    for (name, map) in [("bricks", bricks_normal_map(256)), ("tile", tile_normal_map(256))] {
        let map = map.expect("map");
        let normals = normal_map::decode_image(&map);
        let flat = normals.iter().filter(|n| n.z > 0.95).count();
        assert!(flat > normals.len() / 2, "{name}: only {flat} of {} texels face out", normals.len());
        let steep = normals.iter().filter(|n| n.z < 0.9).count();
        assert!(steep > normals.len() / 50, "{name}: hardly any bevel ({steep} texels)");
    }
    // Just above a horizontal mortar joint (the bottom bevel of a brick) the
    // surface falls towards +v, so the normals lean to +y (green above 128).
    let heights = procedural::height_field(128, procedural::bricks_height).expect("field");
    let map = bricks_normal_map(128).expect("map");
    // v = 0.25 (between texel rows 31 and 32 of 128) is the joint between brick
    // rows 1 and 2; its mortar covers rows 30 to 33 and row 29 is on the bevel.
    let falling = (0..128).filter(|&x| heights[28 * 128 + x] > heights[30 * 128 + x] + 0.2).count();
    let green_up = (0..128).filter(|&x| map.get(x, 29)[1] > 140).count();
    assert!(falling > 100 && green_up > 100, "falling {falling}, green above 140 in {green_up} texels");
}

#[test]
fn normal_maps_tile_seamlessly() {
    for (name, map) in [("bricks", bricks_normal_map(64)), ("tile", tile_normal_map(64))] {
        let map = map.expect("map");
        let column_diff = |x0: u32, x1: u32| -> u32 {
            (0..64).map(|y| (0..4).map(|c| u32::from(map.get(x0, y)[c].abs_diff(map.get(x1, y)[c]))).sum::<u32>()).sum()
        };
        let row_diff = |y0: u32, y1: u32| -> u32 {
            (0..64).map(|x| (0..4).map(|c| u32::from(map.get(x, y0)[c].abs_diff(map.get(x, y1)[c]))).sum::<u32>()).sum()
        };
        // The edge columns continue into each other no worse than neighbours inside do.
        let inside_columns = (1..63).map(|x| column_diff(x, x + 1)).max().unwrap_or(0);
        let inside_rows = (1..63).map(|y| row_diff(y, y + 1)).max().unwrap_or(0);
        assert!(column_diff(63, 0) <= inside_columns, "{name}: seam between the last and first column");
        assert!(row_diff(63, 0) <= inside_rows, "{name}: seam between the last and first row");
    }
}

#[test]
fn wrapped_normals_move_with_a_shifted_height_field() {
    // Wrapping makes every texel's neighbours the same whichever texel the
    // field starts at: normals of a rolled field are the rolled normals.
    let (w, h) = (24usize, 16usize);
    let field: Vec<f32> = (0..w * h)
        .map(|i| {
            let uv = Vec2::new((i % w) as f32 / w as f32, (i / w) as f32 / h as f32);
            procedural::tile_height(uv) + 0.3 * (uv.x * std::f32::consts::TAU).sin()
        })
        .collect();
    let (dx, dy) = (7, 5);
    let rolled: Vec<f32> = (0..w * h).map(|i| field[((i / w + dy) % h) * w + (i % w + dx) % w]).collect();
    let a = from_height(&field, w as u32, h as u32, 6.0, true).expect("valid");
    let b = from_height(&rolled, w as u32, h as u32, 6.0, true).expect("valid");
    for i in 0..w * h {
        assert_eq!(b[i], a[((i / w + dy) % h) * w + (i % w + dx) % w], "texel {i}");
    }
}

#[test]
fn bad_height_fields_are_errors_not_panics() {
    assert_eq!(
        from_height(&[0.0; 5], 2, 3, 1.0, true),
        Err(NormalMapError::SizeMismatch { width: 2, height: 3, expected: 6, actual: 5 })
    );
    assert_eq!(from_height(&[], 0, 3, 1.0, true), Err(NormalMapError::Empty { width: 0, height: 3 }));
    assert!(matches!(from_height(&[0.0; 4], 2, 2, f32::INFINITY, true), Err(NormalMapError::BadStrength(_))));
    assert_eq!(
        from_height(&[0.0, f32::NAN, 0.0, 0.0], 2, 2, 1.0, false),
        Err(NormalMapError::NonFiniteHeight { index: 1 })
    );
    assert!(from_height(&[], u32::MAX, u32::MAX, 1.0, true).is_err());
    assert!(normal_map::encode_image(&[Vec3::Z; 4], &[1.0; 3], 2, 2).is_err());
    // One texel and one row are fine: no neighbours means flat.
    assert_eq!(from_height(&[0.7], 1, 1, 1.0, true), Ok(vec![Vec3::Z]));
    let row = from_height(&[0.0, 1.0, 0.0], 3, 1, 1.0, false).expect("a row");
    assert!(row.iter().all(|n| n.y == 0.0 && n.is_finite()));
}
