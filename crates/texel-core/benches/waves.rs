//! CPU cost of the Hills and Waves scene's water: one solver step (the book's
//! 128 x 128 grid) and writing the grid's vertices for upload.
//!
//! `cargo bench -p texel-core --bench waves`

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use texel_core::waves::{WaveParams, Waves};

fn waves(c: &mut Criterion) {
    let mut waves = Waves::new(WaveParams::default(), 7);
    // Start from moving water, as the scene has after a few seconds.
    for _ in 0..300 {
        waves.update(1.0 / 60.0, true);
    }
    c.bench_function("waves step 128x128", |b| b.iter(|| black_box(&mut waves).step()));
    let mut vertices = Vec::new();
    c.bench_function("waves write_vertices 128x128", |b| b.iter(|| black_box(&waves).write_vertices(&mut vertices)));
    c.bench_function("waves one 60 Hz frame (update + vertices)", |b| {
        b.iter(|| {
            waves.update(1.0 / 60.0, true);
            waves.write_vertices(&mut vertices);
        })
    });
}

criterion_group!(benches, waves);
criterion_main!(benches);
