//! Any bytes through the DDS reader: parse with small limits, then decode
//! every surface (and every 2D mip chain for the CPU sampler). Refusals are
//! fine; a panic, an abort, a timeout or an out-of-memory is a bug.
#![no_main]

use libfuzzer_sys::fuzz_target;
use texel_core::dds::{DdsFile, DdsLimits};

fuzz_target!(|data: &[u8]| {
    // Small caps keep every input fast: at most 8 MiB decoded per file.
    let limits = DdsLimits { max_dimension: 1024, max_array_layers: 12, max_decoded_bytes: 8 << 20 };
    let Ok(file) = DdsFile::parse(data, &limits) else { return };
    let _ = file.info();
    for layer in 0..file.array_size() {
        for face in 0..file.faces() {
            for mip in 0..file.mip_levels() {
                let _ = file.surface_bytes(layer, face, mip);
                let (_, _, depth) = file.mip_size(mip);
                for slice in 0..depth {
                    let _ = file.decode(layer, face, mip, slice);
                }
            }
            if !file.is_volume() {
                let _ = file.to_texture2d(layer, face);
            }
        }
    }
});
