//! The viewer's orbit camera: DESIGN.md's (θ, φ, radius) about a target, with the input
//! mappings as pure functions of pixels so they are unit-tested without a window.
//!
//! Every mapping is exact, not an approximation: pan moves the target so that the point on the
//! target's focal plane under the cursor stays under it; zoom scales the distance about the
//! point under the cursor on that plane. Eased transitions (framing, focusing, switching
//! cameras) end exactly on their goal, and an idle camera does not change by a bit.

use glam::{Vec2, Vec3};

use super::bounds::Aabb;
use super::camera::{orbit_direction, Camera};

/// φ stays this far from the poles, where the azimuth degenerates.
const POLE_MARGIN_DEG: f32 = 0.5;
/// Orbit speed: a drag across the viewport's height turns the camera by 180°.
const DEGREES_PER_VIEWPORT: f32 = 180.0;
/// One wheel step scales the distance by this factor (towards the cursor).
const ZOOM_PER_STEP: f32 = 0.85;
/// Length of eased transitions, seconds.
pub const TRANSITION_SECONDS: f32 = 0.3;

/// The viewer's camera state: spherical coordinates about `target` in DESIGN.md's convention.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    /// The world-space point the camera orbits and looks at.
    pub target: Vec3,
    /// Azimuth θ about +Y, from +Z towards +X, in degrees (`rotate` wraps it to [−180, 180)).
    pub theta_deg: f32,
    /// Polar angle φ from +Y in degrees (`rotate` keeps it 0.5° away from the poles).
    pub phi_deg: f32,
    /// Distance from the target to the eye, world units.
    pub radius: f32,
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

impl Orbit {
    /// The orbit that places a camera where `camera` is, looking at its target.
    pub fn from_camera(camera: &Camera) -> Self {
        let offset = camera.eye - camera.target;
        let radius = offset.length().max(1e-4);
        let d = offset / radius;
        Self {
            target: camera.target,
            theta_deg: d.x.atan2(d.z).to_degrees(),
            phi_deg: d.y.clamp(-1.0, 1.0).acos().to_degrees(),
            radius,
            fov_y: camera.fov_y,
        }
    }

    /// The same camera `glint render --orbit θ,φ,r --target … --fov …` uses.
    pub fn camera(&self) -> Camera {
        Camera::orbit(self.target, self.theta_deg, self.phi_deg, self.radius, self.fov_y)
    }

    /// The camera position: `target + radius · orbit_direction(θ, φ)`.
    pub fn eye(&self) -> Vec3 {
        self.target + self.radius * orbit_direction(self.theta_deg, self.phi_deg)
    }

    /// Camera basis (right, up) in world space.
    fn basis(&self) -> (Vec3, Vec3) {
        let forward = -orbit_direction(self.theta_deg, self.phi_deg);
        let right = forward.cross(Vec3::Y).normalize_or(Vec3::X);
        (right, right.cross(forward))
    }

    /// Left drag by `delta` pixels in a viewport `height` pixels tall: dragging right turns
    /// the scene right (the camera moves left), dragging down tilts it towards the viewer.
    pub fn rotate(&mut self, delta: Vec2, height: f32) {
        if delta == Vec2::ZERO {
            return;
        }
        let degrees = DEGREES_PER_VIEWPORT / height.max(1.0);
        self.theta_deg = wrap_degrees(self.theta_deg - delta.x * degrees);
        self.phi_deg = (self.phi_deg - delta.y * degrees).clamp(POLE_MARGIN_DEG, 180.0 - POLE_MARGIN_DEG);
    }

    /// World units per pixel on the plane through the target facing the camera.
    fn units_per_pixel(&self, height: f32) -> f32 {
        2.0 * self.radius * (self.fov_y * 0.5).tan() / height.max(1.0)
    }

    /// Right/middle drag: the scene follows the cursor (screen y grows downwards).
    pub fn pan(&mut self, delta: Vec2, height: f32) {
        let (right, up) = self.basis();
        let scale = self.units_per_pixel(height);
        self.target += (-right * delta.x + up * delta.y) * scale;
    }

    /// Wheel `steps` (positive = in) with the cursor at `cursor` pixels in a `viewport`:
    /// the distance scales by ZOOM_PER_STEP^steps about the focal-plane point under the cursor.
    pub fn zoom(&mut self, steps: f32, cursor: Vec2, viewport: Vec2) {
        if steps == 0.0 {
            return;
        }
        let factor = ZOOM_PER_STEP.powf(steps);
        let anchor = self.focal_point(cursor, viewport);
        self.target = anchor + (self.target - anchor) * factor;
        self.radius *= factor;
    }

    /// The point on the target's focal plane under pixel `cursor`.
    pub fn focal_point(&self, cursor: Vec2, viewport: Vec2) -> Vec3 {
        let (right, up) = self.basis();
        let scale = self.units_per_pixel(viewport.y);
        let from_centre = cursor - viewport * 0.5;
        self.target + (right * from_centre.x - up * from_centre.y) * scale
    }

    /// The world-space ray through pixel `cursor` (origin, unit direction).
    pub fn ray(&self, cursor: Vec2, viewport: Vec2) -> (Vec3, Vec3) {
        let eye = self.eye();
        (eye, (self.focal_point(cursor, viewport) - eye).normalize())
    }

    /// Keeps the eye and turns to look at `point` (double-click focus).
    pub fn focused_on(&self, point: Vec3) -> Self {
        let eye = self.eye();
        Self::from_camera(&Camera::look_at(eye, point, self.fov_y))
    }

    /// The same angles, at the distance that frames `bounds` (the `F` key).
    pub fn framing(&self, bounds: &Aabb, aspect: f32) -> Self {
        if bounds.is_empty() {
            return *self;
        }
        Self::from_camera(&Camera::framing(bounds, self.theta_deg, self.phi_deg, self.fov_y, aspect))
    }

    /// Pixel position of a world point (for tests and picking checks).
    pub fn project(&self, point: Vec3, viewport: Vec2) -> Vec2 {
        let camera = self.camera();
        let clip = camera.projection(viewport.x / viewport.y) * camera.view() * point.extend(1.0);
        let ndc = clip.truncate().truncate() / clip.w;
        Vec2::new((ndc.x + 1.0) * 0.5 * viewport.x, (1.0 - ndc.y) * 0.5 * viewport.y)
    }
}

fn wrap_degrees(a: f32) -> f32 {
    (a + 180.0).rem_euclid(360.0) - 180.0
}

/// An eased move between two camera states. `advance` reaches exactly `to` once the elapsed time reaches the duration.
#[derive(Clone, Copy, Debug)]
pub struct Transition {
    /// The state at the start (θ adjusted by `new` so the move turns the short way round).
    pub from: Orbit,
    /// The state at the end, returned exactly once `elapsed` reaches `TRANSITION_SECONDS`.
    pub to: Orbit,
    /// Seconds since the transition began.
    pub elapsed: f32,
}

impl Transition {
    /// A transition from `from` to `to`, starting now and turning θ the short way round.
    pub fn new(from: Orbit, to: Orbit) -> Self {
        // Turn the short way round.
        let mut from = from;
        from.theta_deg = to.theta_deg + wrap_degrees(from.theta_deg - to.theta_deg);
        Self { from, to, elapsed: 0.0 }
    }

    /// Advances by `dt` seconds; returns the camera and whether the transition has ended.
    pub fn advance(&mut self, dt: f32) -> (Orbit, bool) {
        self.elapsed += dt;
        let t = self.elapsed / TRANSITION_SECONDS;
        if t >= 1.0 {
            return (self.to, true);
        }
        let s = t * t * (3.0 - 2.0 * t); // smoothstep
        let lerp = |a: f32, b: f32| a + (b - a) * s;
        let orbit = Orbit {
            target: self.from.target.lerp(self.to.target, s),
            theta_deg: lerp(self.from.theta_deg, self.to.theta_deg),
            phi_deg: lerp(self.from.phi_deg, self.to.phi_deg),
            // Distance eases geometrically so zoom speed looks even.
            radius: self.from.radius * (self.to.radius / self.from.radius).powf(s),
            fov_y: lerp(self.from.fov_y, self.to.fov_y),
        };
        (orbit, false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const VIEWPORT: Vec2 = Vec2::new(1280.0, 720.0);

    fn orbit() -> Orbit {
        Orbit { target: Vec3::new(0.3, -0.2, 0.1), theta_deg: 30.0, phi_deg: 70.0, radius: 4.0, fov_y: 0.8 }
    }

    fn close(a: Vec2, b: Vec2, tolerance: f32) -> bool {
        a.distance(b) <= tolerance
    }

    #[test]
    fn camera_round_trips_through_the_orbit() {
        let o = orbit();
        let back = Orbit::from_camera(&o.camera());
        assert!(back.eye().distance(o.eye()) < 1e-5, "{back:?} vs {o:?}");
        assert!((back.radius - o.radius).abs() < 1e-5);
        assert_eq!(o.camera(), Camera::orbit(o.target, 30.0, 70.0, 4.0, 0.8), "the same camera as --orbit");
    }

    #[test]
    fn rotate_keeps_target_and_distance_and_clamps_at_the_poles() {
        let mut o = orbit();
        o.rotate(Vec2::new(360.0, 0.0), VIEWPORT.y);
        assert!((o.theta_deg - (30.0 - 90.0)).abs() < 1e-4, "half a viewport height turns 90°: {}", o.theta_deg);
        assert_eq!((o.target, o.radius), (orbit().target, orbit().radius));
        o.rotate(Vec2::new(0.0, 10_000.0), VIEWPORT.y);
        assert_eq!(o.phi_deg, POLE_MARGIN_DEG, "cannot tip over the pole");
        o.rotate(Vec2::new(0.0, -10_000.0), VIEWPORT.y);
        assert_eq!(o.phi_deg, 180.0 - POLE_MARGIN_DEG);
    }

    #[test]
    fn pan_moves_the_scene_with_the_cursor() {
        let mut o = orbit();
        let point = o.target; // a point on the focal plane, at the centre of the view
        let before = o.project(point, VIEWPORT);
        let drag = Vec2::new(120.0, -45.0);
        o.pan(drag, VIEWPORT.y);
        let after = o.project(point, VIEWPORT);
        assert!(close(after, before + drag, 0.05), "moved from {before} to {after}, drag {drag}");
        assert_eq!(o.radius, orbit().radius);
    }

    #[test]
    fn zoom_keeps_the_point_under_the_cursor() {
        for cursor in [Vec2::new(900.0, 200.0), Vec2::new(10.0, 700.0), VIEWPORT * 0.5] {
            let mut o = orbit();
            let anchor = o.focal_point(cursor, VIEWPORT);
            assert!(close(o.project(anchor, VIEWPORT), cursor, 0.05), "focal_point inverts project");
            o.zoom(3.0, cursor, VIEWPORT);
            assert!(close(o.project(anchor, VIEWPORT), cursor, 0.05), "anchor drifted from {cursor}");
            assert!((o.radius - 4.0 * ZOOM_PER_STEP.powi(3)).abs() < 1e-5);
            o.zoom(-3.0, cursor, VIEWPORT);
            assert!(o.eye().distance(orbit().eye()) < 1e-4, "zooming in then out returns");
        }
    }

    #[test]
    fn ray_through_a_pixel_hits_what_projects_there() {
        let o = orbit();
        let cursor = Vec2::new(400.0, 500.0);
        let (origin, direction) = o.ray(cursor, VIEWPORT);
        let point = origin + direction * 3.0;
        assert!(close(o.project(point, VIEWPORT), cursor, 0.05));
    }

    #[test]
    fn focus_keeps_the_eye_and_centres_the_point() {
        let o = orbit();
        let point = Vec3::new(1.0, 0.5, -0.3);
        let f = o.focused_on(point);
        assert!(f.eye().distance(o.eye()) < 1e-4);
        assert!(close(f.project(point, VIEWPORT), VIEWPORT * 0.5, 0.05));
    }

    #[test]
    fn transitions_end_exactly_and_idle_cameras_do_not_drift() {
        let from = orbit();
        let to = Orbit { theta_deg: -170.0, radius: 9.0, ..orbit() };
        let mut t = Transition::new(from, to);
        let (mid, done) = t.advance(TRANSITION_SECONDS * 0.5);
        assert!(!done && mid != to);
        // 30° → −170° goes the short way (+160°, through ±180°), so halfway is 110°, not −70°.
        assert!((wrap_degrees(mid.theta_deg) - 110.0).abs() < 1e-3, "{}", mid.theta_deg);
        let (end, done) = t.advance(TRANSITION_SECONDS);
        assert!(done);
        assert_eq!(end, to, "ends bit-exactly on the goal");
        let idle = end;
        let mut o = end;
        o.rotate(Vec2::ZERO, VIEWPORT.y);
        o.pan(Vec2::ZERO, VIEWPORT.y);
        o.zoom(0.0, Vec2::new(5.0, 5.0), VIEWPORT);
        assert_eq!(o, idle, "no input, no change");
    }
}
