//! The address-bar fragment that opens Texel Lab in a given place:
//! `#scene=NAME&lesson=ID&set=PATH=VALUE&set=...&inspect=X,Y&exercise=ID&work=PATH=VALUE`. Parsing and writing it
//! are plain string work (the web build reads and writes `location.hash`).

/// What a link names. Unknown parts are ignored (and said in `ignored`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Link {
    pub scene: Option<String>,
    pub lesson: Option<String>,
    /// `path=value` assignments, percent-decoded.
    pub set: Vec<String>,
    /// `inspect=0.5,0.25`: the texel inspector on, at this point of the
    /// picture (fractions of its width and height from the top left).
    pub inspect: Option<String>,
    /// `exercise=ID`: the exercise being done.
    pub exercise: Option<String>,
    /// `work=PATH=VALUE`: the exercise's work (what the student typed), percent-decoded.
    pub work: Vec<String>,
    /// `student=ID`: whose work it is; the id picks the student's own problem.
    pub student: Option<String>,
    /// `hints=N`: how many of the exercise's hints were shown.
    pub hints: u32,
    /// `solution=shown`: the exercise's solution was shown.
    pub solution_shown: bool,
    /// Parts that are none of the above.
    pub ignored: Vec<String>,
}

fn hex(byte: u8) -> Option<u8> {
    match byte {
        b'0'..=b'9' => Some(byte - b'0'),
        b'a'..=b'f' => Some(byte - b'a' + 10),
        b'A'..=b'F' => Some(byte - b'A' + 10),
        _ => None,
    }
}

/// `%XX` sequences decoded (a malformed one is kept as written).
pub fn percent_decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%'
            && let (Some(high), Some(low)) =
                (bytes.get(i + 1).copied().and_then(hex), bytes.get(i + 2).copied().and_then(hex))
        {
            out.push(high * 16 + low);
            i += 3;
            continue;
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Everything but letters, digits and `-_.~=,[]:` percent-encoded, so a
/// value with `&` or `#` survives the fragment.
pub fn percent_encode(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for byte in text.bytes() {
        if byte.is_ascii_alphanumeric() || b"-_.~=,[]:".contains(&byte) {
            out.push(char::from(byte));
        } else {
            out.push_str(&format!("%{byte:02X}"));
        }
    }
    out
}

impl Link {
    /// Names nothing (the page was opened without a fragment).
    pub fn is_empty(&self) -> bool {
        self.scene.is_none()
            && self.lesson.is_none()
            && self.set.is_empty()
            && self.inspect.is_none()
            && self.exercise.is_none()
            && self.work.is_empty()
            && self.student.is_none()
            && self.hints == 0
            && !self.solution_shown
            && self.ignored.is_empty()
    }

    /// Reads a fragment, with or without its `#`.
    pub fn parse(fragment: &str) -> Self {
        let mut link = Link::default();
        for part in fragment.trim_start_matches('#').split('&').filter(|p| !p.is_empty()) {
            if let Some(scene) = part.strip_prefix("scene=") {
                link.scene = Some(percent_decode(scene));
            } else if let Some(lesson) = part.strip_prefix("lesson=") {
                link.lesson = Some(percent_decode(lesson));
            } else if let Some(set) = part.strip_prefix("set=") {
                link.set.push(percent_decode(set));
            } else if let Some(at) = part.strip_prefix("inspect=") {
                link.inspect = Some(percent_decode(at));
            } else if let Some(exercise) = part.strip_prefix("exercise=") {
                link.exercise = Some(percent_decode(exercise));
            } else if let Some(work) = part.strip_prefix("work=") {
                link.work.push(percent_decode(work));
            } else if let Some(student) = part.strip_prefix("student=") {
                link.student = Some(percent_decode(student)).filter(|id| !id.trim().is_empty());
            } else if let Some(hints) = part.strip_prefix("hints=").and_then(|n| n.parse().ok()) {
                link.hints = hints;
            } else if part == "solution=shown" {
                link.solution_shown = true;
            } else {
                link.ignored.push(percent_decode(part));
            }
        }
        link
    }

    /// The fragment, with its `#`.
    pub fn to_fragment(&self) -> String {
        let mut parts = Vec::new();
        if let Some(scene) = &self.scene {
            parts.push(format!("scene={}", percent_encode(scene)));
        }
        if let Some(lesson) = &self.lesson {
            parts.push(format!("lesson={}", percent_encode(lesson)));
        }
        parts.extend(self.set.iter().map(|set| format!("set={}", percent_encode(set))));
        parts.extend(self.inspect.iter().map(|at| format!("inspect={}", percent_encode(at))));
        parts.extend(self.exercise.iter().map(|id| format!("exercise={}", percent_encode(id))));
        parts.extend(self.work.iter().map(|work| format!("work={}", percent_encode(work))));
        parts.extend(self.student.iter().map(|id| format!("student={}", percent_encode(id))));
        if self.hints > 0 {
            parts.push(format!("hints={}", self.hints));
        }
        if self.solution_shown {
            parts.push("solution=shown".to_owned());
        }
        format!("#{}", parts.join("&"))
    }

    /// The `inspect=` point as fractions in 0..1, if it is one.
    pub fn inspect_point(&self) -> Option<[f32; 2]> {
        let (x, y) = self.inspect.as_deref()?.split_once(',')?;
        let (x, y) = (x.trim().parse::<f32>().ok()?, y.trim().parse::<f32>().ok()?);
        ((0.0..=1.0).contains(&x) && (0.0..=1.0).contains(&y)).then_some([x, y])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn links_round_trip() {
        let link = Link {
            scene: Some("crate".into()),
            lesson: Some("magnification".into()),
            set: vec!["camera.radius=4".into(), "sampler.border_color=[1,0.5,0,1]".into(), "a=b&c#d".into()],
            inspect: Some("0.5,0.25".into()),
            exercise: Some("surface-maths".into()),
            work: vec!["attempt=2".into(), "s=0.125".into()],
            student: Some("2024-1234 김".into()),
            hints: 2,
            solution_shown: true,
            ignored: Vec::new(),
        };
        assert_eq!(Link::parse(&link.to_fragment()), link);
        assert_eq!(link.inspect_point(), Some([0.5, 0.25]));
        assert_eq!(Link::parse("#inspect=2,0").inspect_point(), None, "outside the picture");
        assert_eq!(Link::parse("#scene=normal-map&set=normal_map.enabled%3Dfalse").set, ["normal_map.enabled=false"]);
        let odd = Link::parse("#lesson=x&junk&set=%zz");
        assert_eq!(
            (odd.lesson.as_deref(), odd.ignored.as_slice(), odd.set.as_slice()),
            (Some("x"), &["junk".to_owned()][..], &["%zz".to_owned()][..])
        );
        assert_eq!(Link::parse(""), Link::default());
    }
}
