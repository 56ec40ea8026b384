//! `D3D12_TEXTURE_ADDRESS_MODE`: wrap, mirror, clamp, border and mirror once,
//! their names, and how each maps a tap's texel coordinate into the texture.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::ParseNameError;

/// `D3D12_TEXTURE_ADDRESS_MODE`: what happens to a tap outside `[0, N-1]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AddressMode {
    /// Tile: `t mod N`.
    #[default]
    Wrap,
    /// Tile with every other copy flipped: reflect with period `2N`.
    Mirror,
    /// Repeat the edge texel: clamp to `[0, N-1]`.
    Clamp,
    /// Out-of-range taps take the sampler's border colour.
    Border,
    /// Mirror once around 0, then clamp.
    MirrorOnce,
}

const ADDRESS_PREFIX: &str = "D3D12_TEXTURE_ADDRESS_MODE_";

impl AddressMode {
    pub const ALL: [AddressMode; 5] = [Self::Wrap, Self::Mirror, Self::Clamp, Self::Border, Self::MirrorOnce];

    pub fn d3d12_name(self) -> &'static str {
        match self {
            Self::Wrap => "D3D12_TEXTURE_ADDRESS_MODE_WRAP",
            Self::Mirror => "D3D12_TEXTURE_ADDRESS_MODE_MIRROR",
            Self::Clamp => "D3D12_TEXTURE_ADDRESS_MODE_CLAMP",
            Self::Border => "D3D12_TEXTURE_ADDRESS_MODE_BORDER",
            Self::MirrorOnce => "D3D12_TEXTURE_ADDRESS_MODE_MIRROR_ONCE",
        }
    }

    /// The numeric `D3D12_TEXTURE_ADDRESS_MODE` value (1-5).
    pub fn d3d12_value(self) -> u32 {
        match self {
            Self::Wrap => 1,
            Self::Mirror => 2,
            Self::Clamp => 3,
            Self::Border => 4,
            Self::MirrorOnce => 5,
        }
    }

    /// The CLI / serde spelling: `wrap`, `mirror`, `clamp`, `border`, `mirror_once`.
    pub fn cli_name(self) -> &'static str {
        match self {
            Self::Wrap => "wrap",
            Self::Mirror => "mirror",
            Self::Clamp => "clamp",
            Self::Border => "border",
            Self::MirrorOnce => "mirror_once",
        }
    }

    /// Parses `wrap` ... `mirror_once` or the D3D12 name, in any case.
    pub fn from_name(name: &str) -> Result<AddressMode, ParseNameError> {
        let upper = name.trim().to_ascii_uppercase();
        let short = upper.strip_prefix(ADDRESS_PREFIX).unwrap_or(&upper);
        Self::ALL
            .into_iter()
            .find(|mode| mode.cli_name().eq_ignore_ascii_case(short))
            .ok_or_else(|| ParseNameError::UnknownAddressMode(name.to_owned()))
    }

    /// Maps the integer texel coordinate of one tap into `[0, size-1]`, or
    /// `None` where the tap takes the border colour (BORDER outside the
    /// texture, or a zero-sized axis). Works on the whole `i64` range.
    pub fn resolve(self, texel: i64, size: u32) -> Option<u32> {
        if size == 0 {
            return None;
        }
        let n = i64::from(size);
        let last = n - 1;
        // Reflecting about the edge at coordinate 0 maps texel -1 to 0, -2 to 1, ...
        // (`-1 - t` cannot overflow for any i64).
        let reflect_about_zero = |t: i64| if t < 0 { -1 - t } else { t };
        let resolved = match self {
            Self::Wrap => texel.rem_euclid(n),
            Self::Mirror => {
                let period = 2 * n;
                let m = texel.rem_euclid(period);
                if m < n { m } else { period - 1 - m }
            }
            Self::Clamp => texel.clamp(0, last),
            Self::Border => {
                if !(0..n).contains(&texel) {
                    return None;
                }
                texel
            }
            Self::MirrorOnce => reflect_about_zero(texel).clamp(0, last),
        };
        u32::try_from(resolved).ok()
    }
}

impl fmt::Display for AddressMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.cli_name())
    }
}

impl FromStr for AddressMode {
    type Err = ParseNameError;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        Self::from_name(name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_is_modulo_n_at_and_beyond_the_edges() {
        let wrap = |t| AddressMode::Wrap.resolve(t, 4);
        assert_eq!([wrap(0), wrap(3), wrap(4), wrap(5)], [Some(0), Some(3), Some(0), Some(1)]);
        assert_eq!([wrap(-1), wrap(-4), wrap(-5)], [Some(3), Some(0), Some(3)]);
        assert_eq!(AddressMode::Wrap.resolve(1_000_000, 256), Some(64));
        assert_eq!(AddressMode::Wrap.resolve(-1_000_000, 256), Some(192));
        assert!(AddressMode::Wrap.resolve(i64::MIN, 7).is_some());
        assert!(AddressMode::Wrap.resolve(i64::MAX, 7).is_some());
    }

    #[test]
    fn mirror_reflects_with_period_two_n() {
        let mirror = |t| AddressMode::Mirror.resolve(t, 4);
        let row: Vec<_> = (-9..=9).map(|t| mirror(t).unwrap()).collect();
        // t = -9..=9: ... 3 2 1 0 | 0 1 2 3 | 3 2 1 0 | 0 1 ...
        assert_eq!(row, [0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1]);
        assert_eq!(AddressMode::Mirror.resolve(1_000_000, 256), Some(64));
        // Mirror is symmetric about the edge between texel -1 and texel 0.
        assert_eq!(AddressMode::Mirror.resolve(-1_000_000, 256), AddressMode::Mirror.resolve(999_999, 256));
        assert_eq!(AddressMode::Mirror.resolve(-1_000_000, 256), Some(63));
        assert!(AddressMode::Mirror.resolve(i64::MIN, 5).is_some());
        assert!(AddressMode::Mirror.resolve(i64::MAX, 5).is_some());
    }

    #[test]
    fn clamp_holds_the_edge_texel() {
        let clamp = |t| AddressMode::Clamp.resolve(t, 4);
        assert_eq!(
            [clamp(-1_000_000), clamp(-1), clamp(0), clamp(3), clamp(4), clamp(1_000_000)],
            [Some(0), Some(0), Some(0), Some(3), Some(3), Some(3)]
        );
        assert_eq!(AddressMode::Clamp.resolve(i64::MIN, 4), Some(0));
    }

    #[test]
    fn border_is_none_exactly_outside_the_texture() {
        let border = |t| AddressMode::Border.resolve(t, 4);
        assert_eq!([border(-1), border(0), border(3), border(4)], [None, Some(0), Some(3), None]);
        assert_eq!(border(1_000_000), None);
        assert_eq!(border(-1_000_000), None);
    }

    #[test]
    fn mirror_once_mirrors_around_zero_then_clamps() {
        let once = |t| AddressMode::MirrorOnce.resolve(t, 4);
        assert_eq!(
            [once(-1), once(-2), once(-4), once(-5), once(-1_000_000)],
            [Some(0), Some(1), Some(3), Some(3), Some(3)]
        );
        assert_eq!([once(0), once(3), once(4), once(1_000_000)], [Some(0), Some(3), Some(3), Some(3)]);
        // Unlike MIRROR it does not come back: texel -9 stays on the edge.
        assert_eq!(AddressMode::Mirror.resolve(-9, 4), Some(0));
        assert_eq!(once(-9), Some(3));
        assert_eq!(AddressMode::MirrorOnce.resolve(i64::MIN, 4), Some(3));
    }

    #[test]
    fn zero_sized_axis_resolves_to_the_border() {
        for mode in AddressMode::ALL {
            assert_eq!(mode.resolve(0, 0), None, "{mode}");
        }
    }

    #[test]
    fn address_mode_names_parse_and_serialise() {
        for mode in AddressMode::ALL {
            assert_eq!(AddressMode::from_name(mode.cli_name()), Ok(mode));
            assert_eq!(AddressMode::from_name(mode.d3d12_name()), Ok(mode));
            assert_eq!(AddressMode::from_name(&mode.cli_name().to_uppercase()), Ok(mode));
            assert_eq!(serde_json::to_string(&mode).unwrap(), format!("\"{}\"", mode.cli_name()));
        }
        assert_eq!(AddressMode::from_name("D3D12_TEXTURE_ADDRESS_MODE_MIRROR_ONCE"), Ok(AddressMode::MirrorOnce));
        assert!(matches!(AddressMode::from_name("repeat"), Err(ParseNameError::UnknownAddressMode(_))));
        assert_eq!(AddressMode::MirrorOnce.d3d12_value(), 5);
    }
}
