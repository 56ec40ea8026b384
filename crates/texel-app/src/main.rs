//! `texel`: natively the command line (and, with no arguments, the desktop
//! app); on the web the entry point Trunk calls.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    texel_app::cli::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {
    texel_app::web::start();
}
