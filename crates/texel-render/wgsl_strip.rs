// How the shipped shaders lose their comments (`wgsl_copies.rs`; texel-topics'
// tests/wgsl.rs finds each file's stripped text in the shaders it validates).

/// `source` without `//` comments (WGSL has no string literals, so every `//` starts one), trailing spaces trimmed.
fn strip_comments(source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    for line in source.lines() {
        let code = line.split("//").next().unwrap_or("");
        out.push_str(code.trim_end());
        out.push('\n');
    }
    out
}
