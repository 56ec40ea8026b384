//! Compiles the code panel's listings where a student pastes them: C++ into
//! the book's framework (`framework.h`, against Microsoft's DirectX-Headers
//! with `g++ -std=c++17 -fsyntax-only`), HLSL into the rest of the demo's
//! Default.hlsl (`harness.hlsl`, with glslang's HLSL front end). Each
//! listing becomes one translation unit; identical units compile once.

pub mod book;
#[cfg(test)]
mod planted;
pub mod run_checks;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use texel_core::lecture::code_path::{Demo, Language, Listing, Placement};

const PCH: &str = include_str!("pch.h");
const FRAMEWORK: &str = include_str!("framework.h");
const HARNESS_HLSL: &str = include_str!("harness.hlsl");
const INSTALL: &str = "the D3D12 code checks need g++, Microsoft's DirectX-Headers and glslang: \
    `apt-get install g++ directx-headers-dev glslang-tools` (`cargo xtask test` installs them)";

/// One translation unit: what it is for, its file name and text, and how to compile it.
#[derive(Clone, Debug)]
pub struct Unit {
    pub language: Language,
    pub text: String,
    /// For HLSL: the stage (`frag`, `vert`) and entry point.
    pub stage: Option<(&'static str, &'static str)>,
}

/// A unit that did not compile: the compiler's words, the unit, and the cases that produced it.
#[derive(Debug)]
pub struct Failure {
    pub cases: Vec<String>,
    pub output: String,
    pub text: String,
}

/// The compilers, checked once, and a folder with the precompiled header.
pub struct Toolchain {
    dir: PathBuf,
}

fn run(command: &mut Command) -> Result<(), String> {
    let shown = format!("{command:?}");
    let output = command.output().map_err(|err| format!("{shown} did not start ({err}); {INSTALL}"))?;
    if output.status.success() {
        Ok(())
    } else {
        Err(format!("{}{}", String::from_utf8_lossy(&output.stdout), String::from_utf8_lossy(&output.stderr)))
    }
}

impl Toolchain {
    /// Panics with what to install when a compiler or the headers are missing: the checks never skip.
    pub fn new() -> Toolchain {
        for header in ["/usr/include/directx/d3dx12.h", "/usr/include/wsl/winadapter.h"] {
            assert!(Path::new(header).exists(), "{header} is missing: {INSTALL}");
        }
        // One folder a toolchain: the tests of one binary run side by side in one process.
        static MADE: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = MADE.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        let dir = std::env::temp_dir().join(format!("texel-d3d12-code-{}-{n}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("a temporary folder");
        std::fs::write(dir.join("pch.h"), PCH).expect("pch.h");
        run(Command::new("g++")
            .args(["-std=c++17", "-x", "c++-header", "-I/usr/include/wsl/stubs", "pch.h", "-o", "pch.h.gch"])
            .current_dir(&dir))
        .unwrap_or_else(|err| panic!("precompiling the DirectX headers failed: {err}\n{INSTALL}"));
        run(Command::new("glslangValidator").arg("--version")).unwrap_or_else(|err| panic!("{err}\n{INSTALL}"));
        Toolchain { dir }
    }

    /// Compiles every unit (each distinct text once, on two threads).
    /// `units` maps a case's label to its units.
    pub fn compile(&self, units: Vec<(String, Unit)>) -> (Counts, Vec<Failure>) {
        let mut distinct: BTreeMap<String, (Unit, Vec<String>)> = BTreeMap::new();
        for (case, unit) in units {
            distinct.entry(unit.text.clone()).or_insert_with(|| (unit, Vec::new())).1.push(case);
        }
        let counts = Counts {
            cpp: distinct.values().filter(|(u, _)| u.language == Language::Cpp).count(),
            hlsl: distinct.values().filter(|(u, _)| u.language == Language::Hlsl).count(),
        };
        let queue = Mutex::new(distinct.into_values().enumerate().collect::<Vec<_>>());
        let failures = Mutex::new(Vec::new());
        std::thread::scope(|scope| {
            for _ in 0..2 {
                scope.spawn(|| {
                    loop {
                        let next = queue.lock().expect("queue").pop();
                        let Some((index, (unit, cases))) = next else { break };
                        if let Err(output) = self.compile_one(index, &unit) {
                            failures.lock().expect("failures").push(Failure { cases, output, text: unit.text });
                        }
                    }
                });
            }
        });
        (counts, failures.into_inner().expect("failures"))
    }

    fn compile_one(&self, index: usize, unit: &Unit) -> Result<(), String> {
        match unit.language {
            Language::Cpp => {
                let file = self.dir.join(format!("unit{index}.cpp"));
                std::fs::write(&file, &unit.text).map_err(|e| e.to_string())?;
                run(Command::new("g++")
                    .args(["-std=c++17", "-fsyntax-only", "-I/usr/include/wsl/stubs", "-Winvalid-pch"])
                    .arg(&file)
                    .current_dir(&self.dir))
            }
            Language::Hlsl => {
                let file = self.dir.join(format!("unit{index}.hlsl"));
                std::fs::write(&file, &unit.text).map_err(|e| e.to_string())?;
                let (stage, entry) = unit.stage.unwrap_or(("frag", "PS"));
                run(Command::new("glslangValidator")
                    .args(["-D", "-V", "-S", stage, "-e", entry, "-o"])
                    .arg(self.dir.join(format!("unit{index}.spv")))
                    .arg(&file))
            }
            Language::Command => Ok(()),
        }
    }
}

impl Drop for Toolchain {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

#[derive(Clone, Copy, Debug, Default)]
pub struct Counts {
    pub cpp: usize,
    pub hlsl: usize,
}

/// A member function's parameters in the book's App and D3DApp classes.
fn parameters(function: &str) -> &'static str {
    match function {
        "Draw"
        | "Update"
        | "AnimateMaterials"
        | "UpdateObjectCBs"
        | "UpdateMaterialCBs"
        | "UpdateMaterialBuffer"
        | "UpdateMainPassCB" => "const GameTimer& gt",
        "DrawRenderItems" => "ID3D12GraphicsCommandList* cmdList, const std::vector<RenderItem*>& ritems",
        _ => "",
    }
}

/// The names a part declares itself, so the harness leaves its own out:
/// `struct Name`, a member `Type name = ...;`, an HLSL `Type name : register(...)`.
fn declared_names(part: &str) -> Vec<String> {
    let mut names = Vec::new();
    for raw in part.lines() {
        let line = raw.split("//").next().unwrap_or("").trim();
        let top_level = !raw.starts_with([' ', '\t']);
        if let Some(rest) = line.strip_prefix("struct ") {
            names.push(rest.split_whitespace().next().unwrap_or("").trim_end_matches([';', '{']).to_owned());
        } else if let Some((left, _)) = line.split_once(" : register(") {
            if let Some(name) = left.split_whitespace().last() {
                names.push(name.split('[').next().unwrap_or(name).to_owned());
            }
        } else if top_level
            && line.contains('(')
            && !line.ends_with(';')
            && let Some(name) = line.split('(').next().and_then(|head| head.split_whitespace().nth(1))
        {
            names.push(name.to_owned());
        } else if let Some((left, _)) = line.split_once(" = ").or_else(|| line.strip_suffix(';').map(|l| (l, ""))) {
            let words: Vec<&str> = left.split_whitespace().collect();
            if words.len() == 2 && words[1].starts_with('m') {
                names.push(words[1].to_owned());
            }
        }
    }
    names.retain(|n| !n.is_empty() && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'));
    names
}

/// A file-scope part: its text added to `file`, and a `TEXEL_HAS_` define for each name it declares.
fn add_file_part(code: &str, defines: &mut String, file: &mut String) {
    for name in declared_names(code) {
        defines.push_str(&format!("#define TEXEL_HAS_{name}\n"));
    }
    file.push_str(code);
    file.push('\n');
}

/// The C++ translation unit of `listing`.
pub fn cpp_unit(listing: &Listing) -> Unit {
    let class = listing.demo.class();
    let mut defines = format!("#include \"pch.h\"\n#define TEXEL_DEMO_{class}\n#define TEXEL_APP {class}\n");
    let mut members: BTreeMap<&str, String> = BTreeMap::new();
    let mut file = String::new();
    let mut excerpts = String::new();
    for (index, part) in listing.parts.iter().enumerate() {
        match part.placement {
            Placement::File => add_file_part(&part.code, &mut defines, &mut file),
            // A member the framework already has is declared twice: that does not compile, as in the book.
            Placement::Member { class: owner } => members.entry(owner).or_default().push_str(&part.code),
            Placement::In { class: owner, function } => {
                let params = parameters(function);
                members.entry(owner).or_default().push_str(&format!("void texel_excerpt_{index}({params});\n"));
                // The lines go where the book's are: its locals there come first.
                excerpts.push_str(&format!(
                    "// {owner}::{function}\nvoid {owner}::texel_excerpt_{index}({params})\n{{\n{}{}\n}}\n",
                    book::locals(listing.demo, function, &part.code),
                    part.code
                ));
            }
            Placement::PixelShader | Placement::VertexShader | Placement::ShaderFile { .. } => {
                panic!("a C++ listing has a shader part: {listing:?}")
            }
        }
    }
    let mut framework = FRAMEWORK.to_owned();
    for (owner, text) in &members {
        let marker = if *owner == "D3DApp" {
            "/*TEXEL_MEMBERS(D3DApp)*/".to_owned()
        } else {
            assert_eq!(*owner, class, "a listing for {class} adds members to {owner}");
            "/*TEXEL_MEMBERS(App)*/".to_owned()
        };
        framework = framework.replace(&marker, text);
    }
    Unit { language: Language::Cpp, text: format!("{defines}{framework}\n{file}\n{excerpts}"), stage: None }
}

/// The HLSL units of `listing`: one per stage it has code for.
pub fn hlsl_units(listing: &Listing) -> Vec<Unit> {
    let mut defines = String::new();
    match listing.demo {
        Demo::NormalMap => defines.push_str("#define TEXEL_NORMAL_MAP\n"),
        Demo::Crate => defines.push_str("#define TEXEL_CRATE\n"),
        Demo::TexColumns | Demo::TexWaves => {}
    }
    // Common.hlsl comes before Default.hlsl's own items, as its #include puts it.
    let (mut common, mut file) = (String::new(), String::new());
    let (mut pixel, mut vertex) = (String::new(), String::new());
    for part in &listing.parts {
        match part.placement {
            Placement::ShaderFile { file: "Common.hlsl" } => add_file_part(&part.code, &mut defines, &mut common),
            Placement::File | Placement::ShaderFile { .. } => add_file_part(&part.code, &mut defines, &mut file),
            Placement::PixelShader => pixel.push_str(&part.code),
            Placement::VertexShader => vertex.push_str(&part.code),
            Placement::Member { .. } | Placement::In { .. } => panic!("an HLSL listing has a C++ part: {listing:?}"),
        }
    }
    let head = format!("{defines}{HARNESS_HLSL}{common}{file}");
    let mut units = Vec::new();
    if !pixel.is_empty() {
        units.push(Unit {
            language: Language::Hlsl,
            text: format!("{head}\nfloat4 PS(VertexOut pin) : SV_Target\n{{\n{pixel}\n    return float4(0.0f, 0.0f, 0.0f, 0.0f);\n}}\n"),
            stage: Some(("frag", "PS")),
        });
    }
    if !vertex.is_empty() {
        units.push(Unit {
            language: Language::Hlsl,
            text: format!("{head}\nVertexOut VS(VertexIn vin)\n{{\n    VertexOut vout = (VertexOut)0.0f;\n{vertex}\n    return vout;\n}}\n"),
            stage: Some(("vert", "VS")),
        });
    }
    if units.is_empty() {
        let (stage, entry, tail) = if file.contains(" PS(") {
            ("frag", "PS", "")
        } else if file.contains(" VS(") {
            ("vert", "VS", "")
        } else {
            ("frag", "PS", "\nfloat4 PS(VertexOut pin) : SV_Target { return float4(0.0f, 0.0f, 0.0f, 0.0f); }\n")
        };
        units.push(Unit { language: Language::Hlsl, text: format!("{head}{tail}"), stage: Some((stage, entry)) });
    }
    units
}

/// Every unit of `listing` (none for a command line).
pub fn units(listing: &Listing) -> Vec<Unit> {
    match listing.language {
        Language::Cpp => vec![cpp_unit(listing)],
        Language::Hlsl => hlsl_units(listing),
        Language::Command => Vec::new(),
    }
}
