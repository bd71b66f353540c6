//! The board the arm points at (seed 002 Fig. 5, 7): a plane in front of the arm with
//! board coordinates in units of the correction distance, so that the four correction
//! targets are (±1, 0) and (0, ±1) (x right, y up), and the pointing error there.

use crate::arm::Ray;
use crate::table::{self, BoardTable, TableError};
use nalgebra::{Point3, Unit, Vector3};
use std::path::Path;

#[derive(Debug, Clone)]
pub struct Board {
    pub centre: Point3<f64>,
    pub right: Unit<Vector3<f64>>,
    pub up: Unit<Vector3<f64>>,
    /// right × up: faces the arm.
    pub normal: Unit<Vector3<f64>>,
    /// The correction distance (m): one board unit.
    pub correction: f64,
}

impl Board {
    pub fn new(t: &BoardTable, path: &Path) -> Result<Board, TableError> {
        table::finite(path, "board centre", &t.centre)?;
        let right = Vector3::from(table::direction(path, "board right", t.right)?);
        let up = Vector3::from(table::direction(path, "board up", t.up)?);
        if right.dot(&up).abs() > 1e-9 {
            return Err(TableError::new(path, "board right and up must be perpendicular"));
        }
        if !(t.correction > 0.0 && t.correction.is_finite()) {
            return Err(TableError::new(path, "board correction must be a distance > 0"));
        }
        Ok(Board {
            centre: Point3::from(t.centre),
            right: Unit::new_unchecked(right),
            up: Unit::new_unchecked(up),
            normal: Unit::new_normalize(right.cross(&up)),
            correction: t.correction,
        })
    }

    /// The point at board coordinates (x, y).
    pub fn point(&self, x: f64, y: f64) -> Point3<f64> {
        self.centre + self.correction * (x * self.right.into_inner() + y * self.up.into_inner())
    }

    /// Board coordinates of a point (projected onto the plane).
    pub fn coordinates(&self, p: &Point3<f64>) -> (f64, f64) {
        let d = p - self.centre;
        (d.dot(&self.right) / self.correction, d.dot(&self.up) / self.correction)
    }

    /// Where the ray meets the board, if it points at its face (from in front of it).
    pub fn hit(&self, ray: &Ray) -> Option<Point3<f64>> {
        let towards = ray.direction.dot(&self.normal);
        let height = (ray.tip - self.centre).dot(&self.normal);
        if towards >= -1e-9 || height <= 0.0 {
            return None;
        }
        Some(ray.tip + ray.direction.into_inner() * (-height / towards))
    }

    /// The pointing error (m): the distance on the board between where the ray meets it
    /// and the target; `None` when the finger does not point at the board.
    pub fn error(&self, ray: &Ray, target: &Point3<f64>) -> Option<f64> {
        self.hit(ray).map(|h| (h - target).norm())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Arm;

    #[test]
    fn board_coordinates_round_trip_and_corrections_are_a_correction_away() {
        let b = Arm::shipped().unwrap().board;
        for (x, y) in [(0.0, 0.0), (1.0, 0.0), (0.0, -1.0), (0.3, 0.7)] {
            let (u, v) = b.coordinates(&b.point(x, y));
            assert!((u - x).abs() < 1e-12 && (v - y).abs() < 1e-12);
        }
        assert!(((b.point(1.0, 0.0) - b.centre).norm() - 0.25).abs() < 1e-12);
        // Board right is the arm's right (−y), up is up.
        assert!(b.point(1.0, 0.0).y < b.centre.y && b.point(0.0, 1.0).z > b.centre.z);
    }

    #[test]
    fn a_ray_meets_the_board_only_from_in_front_of_it() {
        let b = Arm::shipped().unwrap().board;
        let target = b.point(0.4, -0.2);
        let tip = Point3::new(0.5, 0.0, 0.0);
        let towards = Ray { tip, direction: Unit::new_normalize(target - tip) };
        assert!(b.error(&towards, &target).unwrap() < 1e-12);
        let away = Ray { tip, direction: -towards.direction };
        assert_eq!(b.hit(&away), None);
        let behind =
            Ray { tip: Point3::new(2.0, 0.0, 0.0), direction: Unit::new_normalize(Vector3::new(-1.0, 0.0, 0.0)) };
        assert_eq!(b.hit(&behind), None);
        // 1 cm to the side of the target along the board: 10 mm.
        let side = b.point(0.4, -0.2) + 0.01 * b.up.into_inner();
        let off = Ray { tip, direction: Unit::new_normalize(side - tip) };
        assert!((b.error(&off, &target).unwrap() - 0.01).abs() < 1e-12);
    }
}
