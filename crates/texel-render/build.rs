include!("wgsl_copies.rs");
