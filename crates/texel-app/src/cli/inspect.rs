//! `texel inspect`: the texel inspector's report for one pixel of a
//! rendered frame, as rows or JSON (for slides and for tests).

use anyhow::{Context as _, bail};
use texel_render::GpuContext;
use texel_render::scene::{FrameInfo, render_to_image};

#[derive(Debug, clap::Args)]
pub struct InspectArgs {
    /// The frame, as `texel render` takes it (`--out` is not written).
    #[command(flatten)]
    pub frame: super::frame::RenderArgs,
    /// The pixel, `x,y` from the top left of the picture.
    #[arg(long)]
    pub pixel: String,
    /// The whole report as JSON.
    #[arg(long)]
    pub json: bool,
}

fn parse_pixel(text: &str, size: (u32, u32)) -> anyhow::Result<[u32; 2]> {
    let (x, y) = text.split_once(',').with_context(|| format!("`--pixel {text}` is not of the form x,y"))?;
    let x: u32 = x.trim().parse().with_context(|| format!("`{x}` is not a pixel column"))?;
    let y: u32 = y.trim().parse().with_context(|| format!("`{y}` is not a pixel row"))?;
    if x >= size.0 || y >= size.1 {
        bail!("pixel ({x}, {y}) is outside the {} x {} picture", size.0, size.1);
    }
    Ok([x, y])
}

pub fn run(args: &InspectArgs) -> anyhow::Result<()> {
    let frame = &args.frame;
    let size = (frame.width, frame.height);
    let pixel = parse_pixel(&args.pixel, size)?;
    let model = super::frame::frame_model(frame)?;
    let gpu = pollster::block_on(GpuContext::headless(frame.adapter.as_deref()))?;
    let mut scene = super::frame::scene_for(&gpu, &model, frame.open.as_deref())?;
    if !scene.can_inspect() {
        bail!("the {} scene has no texel inspector (it shows no sampled texture)", model.topic().id());
    }
    let time = model.clock().time;
    render_to_image(&gpu, scene.as_mut(), size.0, size.1, FrameInfo { time, interactive: false })?;
    let pending = scene.inspect_pixel(&gpu, size, pixel, time).context("the scene could not be inspected")?;
    let words = pending.wait(&gpu)?;
    let report = scene.inspection_report(&pending, &words)?;
    match (report, args.json) {
        (None, true) => println!("null"),
        (None, false) => println!("pixel ({}, {}) shows no textured item (the background)", pixel[0], pixel[1]),
        (Some(report), true) => println!("{}", serde_json::to_string_pretty(&report)?),
        (Some(report), false) => {
            // The CLI speaks English, whatever the language of the app.
            for (name, value) in report.rows_in(texel_core::lecture::catalogue::EN.inspect) {
                println!("{name}: {value}");
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixels_are_parsed_and_checked() {
        assert_eq!(parse_pixel("3, 4", (10, 10)).ok(), Some([3, 4]));
        assert!(parse_pixel("10,0", (10, 10)).is_err());
        assert!(parse_pixel("3", (10, 10)).is_err());
        assert!(parse_pixel("a,b", (10, 10)).is_err());
    }
}
