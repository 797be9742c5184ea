//! A linear schedule from a start value to an end value over training, as the PPO
//! implementations anneal the learning rate (and rl-zoo the clip range).

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearSchedule {
    pub start: f64,
    pub end: f64,
}

impl LinearSchedule {
    /// From `start` at the beginning of training down to 0 at its end.
    pub fn to_zero(start: f64) -> Self {
        LinearSchedule { start, end: 0.0 }
    }

    /// The value after `progress` in [0, 1] of training (clamped), as start (1 - p) + end p:
    /// exact at both ends, so an anneal to 0 is start (1 - p) to the last bit.
    pub fn at(&self, progress: f64) -> f64 {
        let progress = progress.clamp(0.0, 1.0);
        self.start * (1.0 - progress) + self.end * progress
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_clamps() {
        let s = LinearSchedule::to_zero(1e-3);
        assert_eq!(s.at(0.0), 1e-3);
        assert!((s.at(0.25) - 7.5e-4).abs() < 1e-15);
        assert_eq!(s.at(2.0), 0.0);
        // An anneal to 0 is exactly start * (1 - p), the form rl-zoo's schedules compute.
        for p in [0.1, 0.37, 0.9] {
            assert_eq!(s.at(p), 1e-3 * (1.0 - p));
        }
        let rising = LinearSchedule {
            start: 0.1,
            end: 0.3,
        };
        assert!((rising.at(0.5) - 0.2).abs() < 1e-15);
    }
}
