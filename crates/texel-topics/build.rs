include!("../texel-render/wgsl_copies.rs");
