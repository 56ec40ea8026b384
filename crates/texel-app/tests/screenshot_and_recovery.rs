//! The screenshot button's picture is the one `texel render --link` makes
//! for the copied link; the GPU time comes from timestamp queries where the
//! adapter has them; a destroyed device is noticed (the app then saves and
//! starts again on a new one).

use std::process::Command;
use texel_core::link::Link;
use texel_render::readback::PendingImage;
use texel_render::{FrameInfo, testing};
use texel_topics::registry;

const LINK: &str = "#scene=crate&set=camera.radius=3.25&set=camera.theta=4.4&set=sampler.filter=MIN_MAG_MIP_LINEAR";

#[test]
fn the_screenshot_is_the_picture_texel_render_makes_for_the_link() {
    let gpu = testing::gpu("the screenshot test");
    let link = Link::parse(LINK);
    let entry = registry::find(link.scene.as_deref().expect("scene")).expect("crate");
    let mut scene = (entry.create)(&gpu).expect("the scene starts");
    texel_render::scene::assign(scene.as_mut(), &link.set).expect("the link's state");
    let pending = PendingImage::render(&gpu, scene.as_mut(), (320, 200), FrameInfo { time: 0.0, interactive: false })
        .expect("the picture renders");
    let shot = pending.wait(&gpu).expect("the picture comes back");

    let out = std::env::temp_dir().join(format!("texel-link-{}.png", std::process::id()));
    let status = Command::new(env!("CARGO_BIN_EXE_texel"))
        .args(["render", "--width", "320", "--height", "200", "--out"])
        .arg(&out)
        .args(["--adapter", &testing::adapter_name(), "--link", &format!("http://127.0.0.1:8080/index.html{LINK}")])
        .status()
        .expect("texel runs");
    assert!(status.success());
    let rendered = image::open(&out).expect("texel render wrote a PNG").to_rgba8();
    let _ = std::fs::remove_file(&out);
    assert_eq!((shot.width, shot.height), rendered.dimensions());
    assert!(shot.pixels == rendered.as_raw().as_slice(), "the screenshot and `texel render --link` differ");
}

#[test]
fn a_bad_link_is_refused_by_texel_render_with_its_reason() {
    let output = Command::new(env!("CARGO_BIN_EXE_texel"))
        .args(["render", "--link", "#scene=crate&set=camera.radios=3", "--out", "/dev/null"])
        .output()
        .expect("texel runs");
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("radios") && stderr.contains("radius"), "{stderr}");
}

#[test]
fn the_gpu_timer_measures_a_scene_where_timestamps_exist() {
    let gpu = testing::gpu("the GPU timer test");
    let Some(mut timer) = texel_render::gpu_timer::GpuTimer::new(&gpu, "test") else {
        assert!(!gpu.caps.timestamp_query, "a device with timestamps must get a timer");
        eprintln!("{} has no timestamp queries: the overlay says \"not available\"", gpu.caps.adapter_name);
        return;
    };
    let entry = registry::find("shapes").expect("shapes");
    let mut scene = (entry.create)(&gpu).expect("the scene starts");
    let target = texel_render::RenderTarget::new(&gpu, 640, 360, None).expect("target");
    let mut measured = None;
    for _ in 0..3 {
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        let span = timer.begin(&mut encoder).expect("a free slot");
        scene.render(&gpu, &mut encoder, &target, FrameInfo::default());
        timer.end(&mut encoder, &span);
        gpu.queue.submit([encoder.finish()]);
        timer.submitted(span);
        measured = timer.wait(&gpu);
    }
    let ms = measured.expect("the timestamps came back");
    assert!(ms > 0.0 && ms < 10_000.0, "{ms} ms");
    assert!(gpu.errors.take().is_empty());
}

#[test]
fn a_destroyed_device_is_noticed() {
    let gpu = testing::gpu("the device loss test");
    assert!(gpu.errors.device_lost().is_none());
    gpu.device.destroy();
    let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
    let lost = gpu.errors.device_lost();
    assert!(lost.is_some(), "destroying the device must be reported as a loss");
}
