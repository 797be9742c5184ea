//! A linear schedule from a start value to an end value over training, as the PPO
//! implementations anneal the learning rate (and rl-zoo the clip range).

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearSchedule {
    pub start: f64,
    pub end: f64,
}

impl LinearSchedule {
    pub fn constant(value: f64) -> Self {
        LinearSchedule {
            start: value,
            end: value,
        }
    }

    /// The value after `progress` in [0, 1] of training (clamped).
    pub fn at(&self, progress: f64) -> f64 {
        let progress = progress.clamp(0.0, 1.0);
        self.start + (self.end - self.start) * progress
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_clamps() {
        let s = LinearSchedule {
            start: 1e-3,
            end: 0.0,
        };
        assert_eq!(s.at(0.0), 1e-3);
        assert!((s.at(0.25) - 7.5e-4).abs() < 1e-15);
        assert_eq!(s.at(2.0), 0.0);
        assert_eq!(LinearSchedule::constant(0.2).at(0.7), 0.2);
    }
}
