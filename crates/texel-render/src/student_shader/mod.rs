//! A student's WGSL function inside a scene's shader (the shader exercises):
//! the whole module parsed and validated by naga before anything reaches
//! the GPU, errors placed at the student's own line, and the function as
//! HLSL (`hlsl.rs`, printed from naga's checked module) for the D3D12
//! course beside it.
//!
//! A scene keeps drawing with its last working pipeline while the code
//! does not validate (docs/ARCHITECTURE.md, "Exercises").

mod hlsl;

/// Where the student's code fails, in their own lines (from 1).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ShaderError {
    /// `None` when naga places the error outside the student's code (a name
    /// the scene's shader already uses, say).
    pub line: Option<u32>,
    pub column: Option<u32>,
    pub message: String,
}

impl std::fmt::Display for ShaderError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match (self.line, self.column) {
            (Some(line), Some(column)) => write!(f, "{line}:{column}: {}", self.message),
            (Some(line), None) => write!(f, "{line}: {}", self.message),
            _ => f.write_str(&self.message),
        }
    }
}

/// The student's code, checked: the whole shader's source and the
/// student's functions as HLSL.
#[derive(Clone, Debug, PartialEq)]
pub struct Checked {
    pub source: String,
    pub hlsl: String,
}

/// The whole shader of `prelude` (the scene's shader, which calls the
/// student's function) followed by the student's code, parsed and validated.
pub fn check(prelude: &str, student: &str) -> Result<Checked, ShaderError> {
    let source = format!("{prelude}\n{student}\n");
    // The line after the prelude's last newline and the one added here.
    let first_line = prelude.matches('\n').count() as u32 + 2;
    let place = |location: Option<naga::SourceLocation>, message: String| {
        let (line, column) = match location {
            Some(at) if at.line_number >= first_line => (Some(at.line_number - first_line + 1), Some(at.line_position)),
            _ => (None, None),
        };
        ShaderError { line, column, message }
    };
    let module =
        naga::front::wgsl::parse_str(&source).map_err(|err| place(err.location(&source), err.message().to_owned()))?;
    let info = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
        .validate(&module)
        .map_err(|err| {
            let mut message = err.as_inner().to_string();
            let mut source_error = std::error::Error::source(err.as_inner());
            while let Some(cause) = source_error {
                message.push_str(": ");
                message.push_str(&cause.to_string());
                source_error = cause.source();
            }
            let message = plain(&message);
            // The innermost span (the statement, not the function around it).
            let innermost = err.spans().map(|(span, _)| span.location(&source)).max_by_key(|at| at.offset);
            place(innermost, message)
        })?;
    let names = defined_functions(student);
    let hlsl = hlsl_of(&module, &info, &names);
    Ok(Checked { source, hlsl })
}

/// naga's validation message in a student's words: without its arena
/// handles (`Function [0]`, `Expression [4]`, `Some([3])`) and with types
/// written as WGSL (`vec4<f32>`, not `Vector { size: Quad, .. }`).
fn plain(message: &str) -> String {
    if message.contains("does not match the declared return type") {
        let function = message.split('\'').nth(1).unwrap_or("the function");
        return format!("{function} returns a value whose type is not its declared return type");
    }
    if message.contains("Image coordinate type") {
        return "the texture coordinates' type does not fit the texture (a 2D texture takes a vec2<f32>)".to_owned();
    }
    let mut text = message.to_owned();
    // `Function [0] 'colour' is invalid: ` → `colour: `.
    while let Some(at) = text.find("Function [") {
        let Some(close) = text[at..].find("] '").map(|i| at + i + 3) else { break };
        let Some(end) = text[close..].find("' is invalid: ").map(|i| close + i) else { break };
        let name = text[close..end].to_owned();
        text.replace_range(at..end + "' is invalid: ".len(), &format!("{name}: "));
    }
    for wrapper in ["Expression [", "Statement ["] {
        while let Some(at) = text.find(wrapper) {
            let Some(end) = text[at..].find("] is invalid: ").map(|i| at + i + "] is invalid: ".len()) else { break };
            text.replace_range(at..end, "");
        }
    }
    // `[3] (of type X)` → `X`, types in WGSL.
    while let Some(at) = text.find(" (of type ") {
        let start = text[..at]
            .rfind('[')
            .filter(|&open| text[open + 1..at].trim_end_matches(']').bytes().all(|b| b.is_ascii_digit()));
        let inner = at + " (of type ".len();
        let Some(end) = closing(&text, inner) else { break };
        let ty = wgsl_type(&text[inner..end]);
        text.replace_range(start.unwrap_or(at)..=end, &ty);
    }
    text = text.replace("Some(", "(");
    // Any handle left: `[12]` and `([12])`.
    let mut out = String::with_capacity(text.len());
    let mut rest = text.as_str();
    while let Some(open) = rest.find('[') {
        let close = rest[open..].find(']').map(|i| open + i);
        match close.filter(|&close| close > open + 1 && rest[open + 1..close].bytes().all(|b| b.is_ascii_digit())) {
            Some(close) => {
                out.push_str(rest[..open].trim_end_matches(['(', ' ']));
                rest = rest[close + 1..].trim_start_matches(')');
            }
            None => {
                out.push_str(&rest[..=open]);
                rest = &rest[open + 1..];
            }
        }
    }
    out.push_str(rest);
    out
}

/// Where the parenthesis opened just before `from` closes.
fn closing(text: &str, from: usize) -> Option<usize> {
    let mut depth = 1;
    for (i, c) in text[from..].char_indices() {
        match c {
            '(' | '{' => depth += 1,
            ')' | '}' => {
                depth -= 1;
                if depth == 0 {
                    return Some(from + i);
                }
            }
            _ => {}
        }
    }
    None
}

/// naga's `Debug` of a type (`Vector { size: Quad, scalar: Scalar { kind: Float, width: 4 } }`) as WGSL.
fn wgsl_type(debug: &str) -> String {
    let scalar = if debug.contains("Float") {
        "f32"
    } else if debug.contains("Uint") {
        "u32"
    } else if debug.contains("Sint") {
        "i32"
    } else if debug.contains("Bool") {
        "bool"
    } else {
        return debug.split_whitespace().next().unwrap_or(debug).to_lowercase();
    };
    let size = |word: &str| match word.trim_matches(|c: char| !c.is_alphabetic()) {
        "Bi" => "2",
        "Tri" => "3",
        _ => "4",
    };
    let field = |name: &str| debug.split(name).nth(1).and_then(|rest| rest.split([',', ' ']).find(|w| !w.is_empty()));
    if debug.starts_with("Vector") {
        format!("vec{}<{scalar}>", field("size:").map_or("4", size))
    } else if debug.starts_with("Matrix") {
        format!("mat{}x{}<{scalar}>", field("columns:").map_or("4", size), field("rows:").map_or("4", size))
    } else {
        scalar.to_owned()
    }
}

/// The names of the functions `code` defines (`fn name(`), in order.
fn defined_functions(code: &str) -> Vec<String> {
    code.split("fn ")
        .skip(1)
        .filter_map(|rest| {
            let name: String = rest.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
            (!name.is_empty()).then_some(name)
        })
        .collect()
}

/// The student's functions `names`, as HLSL.
fn hlsl_of(module: &naga::Module, info: &naga::valid::ModuleInfo, names: &[String]) -> String {
    let functions: Vec<String> = names
        .iter()
        .filter_map(|name| {
            let (handle, _) = module.functions.iter().find(|(_, f)| f.name.as_deref() == Some(name.as_str()))?;
            Some(hlsl::function(module, info, handle))
        })
        .collect();
    functions.join("\n\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    const PRELUDE: &str = "@group(0) @binding(0) var map: texture_2d<f32>;\n\
        @group(0) @binding(1) var map_sampler: sampler;\n\
        @fragment fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> { return colour(uv); }";

    #[test]
    fn good_code_checks_and_its_function_is_written_as_hlsl() {
        let student =
            "fn colour(uv: vec2<f32>) -> vec4<f32> {\n    return textureSample(map, map_sampler, uv) * 0.5;\n}";
        let checked = check(PRELUDE, student).expect("valid");
        assert!(checked.source.ends_with(&format!("{student}\n")));
        assert!(checked.hlsl.starts_with("float4 colour(float2 "), "{}", checked.hlsl);
        assert!(checked.hlsl.contains("map.Sample("), "{}", checked.hlsl);
        assert!(checked.hlsl.trim_end().ends_with('}'));
        assert!(!checked.hlsl.contains("fs_main"), "only the student's functions");
    }

    #[test]
    fn the_hlsl_names_the_students_values_and_writes_matrix_products_as_mul() {
        let student = "fn colour(uv: vec2<f32>) -> vec4<f32> {
    let c = cos(uv.x);
    let turn = mat2x2<f32>(c, sin(uv.y), -sin(uv.y), c);
    var p = turn * (uv - vec2<f32>(0.5, 0.5));
    if p.x > 1.0 {
        p = fract(p);
    }
    let colour = mix(textureSample(map, map_sampler, p), vec4<f32>(1.0), 0.25);
    return colour;
}";
        let hlsl = check(PRELUDE, student).expect("valid").hlsl;
        for expected in [
            "float4 colour(float2 uv)",
            "float c = cos(uv.x);",
            "float2x2 turn = float2x2(float2(c, sin(uv.y)), float2(-sin(uv.y), c));",
            "p = mul((uv - float2(0.5, 0.5)), turn);",
            "if ((p.x > 1.0)) {",
            "p = frac(p);",
            "float4 colour = lerp(map.Sample(map_sampler, p), ",
            "return colour;",
        ] {
            assert!(hlsl.contains(expected), "{expected}\n{hlsl}");
        }
    }

    #[test]
    fn a_syntax_error_is_placed_at_the_students_line() {
        let student = "fn colour(uv: vec2<f32>) -> vec4<f32> {\n    let c = vec4<f32>(uv, 0.0, 1.0)\n    return c;\n}";
        let err = check(PRELUDE, student).expect_err("a missing semicolon");
        assert_eq!(err.line, Some(3), "{err}");
        // A prelude that ends its last line counts the same.
        let err = check(&format!("{PRELUDE}\n"), student).expect_err("a missing semicolon");
        assert_eq!(err.line, Some(3), "{err}");
        assert!(err.message.contains(';'), "{err}");
    }

    #[test]
    fn a_type_error_is_placed_in_the_students_function_with_its_cause() {
        let student = "fn colour(uv: vec2<f32>) -> vec4<f32> {\n    return uv;\n}";
        let err = check(PRELUDE, student).expect_err("a vec2 returned as a vec4");
        // naga places a wrong return type at the function (its signature).
        assert_eq!(err.line, Some(1), "{err}");
        assert!(err.message.contains("return"), "{err}");
        assert!(!err.message.contains('[') && !err.message.contains("Some"), "naga's handles: {err}");
        // An operation on two types: the types in WGSL, no handles.
        let student =
            "fn colour(uv: vec2<f32>) -> vec4<f32> {\n    return vec4<f32>(uv, 0.0, 1.0) * vec3<f32>(1.0);\n}";
        let err = check(PRELUDE, student).expect_err("a vec4 times a vec3");
        assert_eq!(err.line, Some(2), "{err}");
        assert!(err.message.contains("vec4<f32> and vec3<f32>") && !err.message.contains('['), "{err}");
        // A missing function is the scene's call that fails: outside the student's lines.
        let err = check(PRELUDE, "fn other() {}").expect_err("no colour function");
        assert_eq!(err.line, None, "{err}");
        assert!(err.message.contains("colour"), "{err}");
    }
}
