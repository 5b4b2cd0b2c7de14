//! [`Axis`]: plotters' f64 axis, with tick labels that only the chart writes.
//!
//! plotters' `RangedCoordf64` carries a default label printer
//! (`FloatPrettyPrinter`, on Rust's float formatting). Every chart here sets
//! its own labels ([`super::short`], in the catalog's decimal separator), so
//! that printer is never called, but it is still linked into the wasm, and
//! with it core's float printing. This newtype delegates the mapping and
//! the key points to `RangedCoordf64` and has no default formatting, which
//! keeps both out (see `crate::digits`).

use plotters::coord::ranged1d::{
    KeyPointHint, NoDefaultFormatting, Ranged, ReversibleRanged, ValueFormatter,
};
use plotters::coord::types::RangedCoordf64;
use std::ops::Range;

/// A linear f64 axis over a data range.
#[derive(Clone)]
pub struct Axis(RangedCoordf64);

impl From<Range<f64>> for Axis {
    fn from(r: Range<f64>) -> Self {
        Axis(r.into())
    }
}

impl Ranged for Axis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.0.map(value, limit)
    }
    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        self.0.key_points(hint)
    }
    fn range(&self) -> Range<f64> {
        self.0.range()
    }
}

impl ReversibleRanged for Axis {
    fn unmap(&self, input: i32, limit: (i32, i32)) -> Option<f64> {
        self.0.unmap(input, limit)
    }
}

impl ValueFormatter<f64> for Axis {
    /// Only reached if a chart forgot its label formatter: the short form.
    fn format(value: &f64) -> String {
        super::short(*value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn maps_and_labels_as_plotters_own_axis() {
        let (ours, theirs) = (Axis::from(0.0..300.0), RangedCoordf64::from(0.0..300.0));
        for v in [0.0, 12.5, 150.0, 299.0] {
            assert_eq!(ours.map(&v, (40, 600)), theirs.map(&v, (40, 600)));
        }
        assert_eq!(ours.key_points(8), theirs.key_points(8));
        assert_eq!(ours.unmap(320, (40, 600)), theirs.unmap(320, (40, 600)));
        assert_eq!(<Axis as ValueFormatter<f64>>::format(&12.5), "12.5");
    }
}
