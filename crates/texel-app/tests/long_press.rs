//! A long press on the viewport, fed to egui as a touch screen sends it
//! (touch events plus the emulated pointer): it inspects once, whether or
//! not a frame lands inside the hold.

use egui::{Event, Pos2, Sense, TouchDeviceId, TouchId, TouchPhase};
use egui_kittest::Harness;
use texel_app::long_press::LongPress;

#[derive(Default)]
struct Viewport {
    tracker: LongPress,
    fired: Vec<Pos2>,
    egui_long_touched: bool,
}

fn harness() -> Harness<'static, Viewport> {
    Harness::builder().with_size((400.0, 300.0)).build_ui_state(
        |ui, state: &mut Viewport| {
            let rect = ui.available_rect_before_wrap();
            let response = ui.allocate_rect(rect, Sense::click_and_drag());
            state.egui_long_touched |= response.long_touched();
            if let Some(at) = state.tracker.observe(ui, &response).fire_at {
                state.fired.push(at);
            }
        },
        Viewport::default(),
    )
}

fn frame(harness: &mut Harness<'_, Viewport>, time: f64, events: Vec<Event>) {
    let input = harness.input_mut();
    input.time = Some(time);
    input.events.extend(events);
    harness.step();
}

fn finger(phase: TouchPhase, pos: Pos2) -> Vec<Event> {
    let touch = Event::Touch { device_id: TouchDeviceId(1), id: TouchId(0), phase, pos, force: None };
    match phase {
        TouchPhase::Start => vec![
            touch,
            Event::PointerMoved(pos),
            Event::PointerButton {
                pos,
                button: egui::PointerButton::Primary,
                pressed: true,
                modifiers: Default::default(),
            },
        ],
        TouchPhase::Move => vec![touch, Event::PointerMoved(pos)],
        _ => vec![
            touch,
            Event::PointerButton {
                pos,
                button: egui::PointerButton::Primary,
                pressed: false,
                modifiers: Default::default(),
            },
            Event::PointerGone,
        ],
    }
}

const AT: Pos2 = Pos2::new(200.0, 150.0);

#[test]
fn a_hold_with_a_frame_inside_inspects_during_the_hold() {
    let mut harness = harness();
    frame(&mut harness, 10.0, vec![]);
    frame(&mut harness, 10.1, finger(TouchPhase::Start, AT));
    frame(&mut harness, 10.5, vec![]);
    assert!(harness.state().fired.is_empty(), "half a second is not yet a long press");
    frame(&mut harness, 11.2, vec![]);
    assert_eq!(harness.state().fired, vec![AT]);
    frame(&mut harness, 11.6, finger(TouchPhase::End, AT));
    assert_eq!(harness.state().fired, vec![AT], "one press inspects once");
}

#[test]
fn a_hold_with_no_frame_inside_inspects_on_release() {
    let mut harness = harness();
    frame(&mut harness, 10.0, vec![]);
    frame(&mut harness, 10.1, finger(TouchPhase::Start, AT));
    frame(&mut harness, 11.6, finger(TouchPhase::End, AT));
    assert_eq!(harness.state().fired, vec![AT]);
    // egui's own long touch needs a frame inside the hold, which is why the app has its own.
    assert!(!harness.state().egui_long_touched);
}

#[test]
fn taps_and_drags_do_not_inspect() {
    let mut harness = harness();
    frame(&mut harness, 10.0, vec![]);
    frame(&mut harness, 10.1, finger(TouchPhase::Start, AT));
    frame(&mut harness, 10.2, finger(TouchPhase::End, AT));
    frame(&mut harness, 11.0, finger(TouchPhase::Start, AT));
    frame(&mut harness, 11.1, finger(TouchPhase::Move, AT + egui::vec2(30.0, 0.0)));
    frame(&mut harness, 12.5, finger(TouchPhase::End, AT + egui::vec2(30.0, 0.0)));
    assert!(harness.state().fired.is_empty(), "a tap and a drag are not long presses");
}
