//! The equations of motion at midship (Yasukawa & Yoshimura 2015, eq. 4) with the
//! forces of eq. 5 (hull + rudder + propeller), the kinematics of the position and
//! heading, the steering gear and the linear wave model of ship-waves, and their
//! classic Runge-Kutta step:
//!
//! ```text
//! (m + mx) u' - (m + my) vm r - xG m r^2 = X            (eq. 4)
//! (m + my) vm' + (m + mx) u r + xG m r'  = Y
//! (IzG + xG^2 m + Jz) r' + xG m (vm' + u r) = N           (then r' + w(t))
//! psi' = r,  north' = u cos psi - vm sin psi,  east' = u sin psi + vm cos psi
//! delta' = steering gear,  x_w1' = x_w2,  x_w2' = -wp^2 x_w1 - 2 lambda wp x_w2 + Kw n
//! ```
//!
//! w(t) = waveYawGain y_w is NomotoShip's wave yaw acceleration, added to r' (not a moment: vm' does not feel it).

use crate::coefficients::MmgCoefficients;
use crate::hull::hull_force_coefficients;
use crate::kinematics::Kinematics;
use crate::propeller::propeller;
use crate::rudder::{rudder_forces, RudderGeometry};
use crate::steering::SteeringGear;
use serde::{Deserialize, Serialize};
use ship_waves::harmonics::WaveSamples;
use ship_waves::hull::{runge_kutta, Hull};
use ship_waves::waves::LinearWaveModel;

/// The continuous state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MotionState {
    /// u [m/s].
    pub surge_velocity: f64,
    /// vm [m/s], at midship, positive to starboard.
    pub sway_velocity: f64,
    /// r [rad/s], positive to starboard (heading increasing).
    pub yaw_rate: f64,
    /// psi [rad], low-frequency heading, continuous (not wrapped).
    pub heading: f64,
    /// Midship position [m].
    pub north_position: f64,
    pub east_position: f64,
    /// delta [rad].
    pub rudder_angle: f64,
    /// x_w1 [m s] and x_w2 = y_w [m] of the linear wave model.
    pub wave_elevation_integral: f64,
    pub wave_elevation_response: f64,
}

const STATES: usize = 9;

impl MotionState {
    /// The speed through the water U = sqrt(u^2 + vm^2) [m/s].
    pub fn speed(&self) -> f64 {
        self.surge_velocity.hypot(self.sway_velocity)
    }

    fn to_array(self) -> [f64; STATES] {
        [
            self.surge_velocity,
            self.sway_velocity,
            self.yaw_rate,
            self.heading,
            self.north_position,
            self.east_position,
            self.rudder_angle,
            self.wave_elevation_integral,
            self.wave_elevation_response,
        ]
    }

    fn from_array(x: [f64; STATES]) -> Self {
        Self {
            surge_velocity: x[0],
            sway_velocity: x[1],
            yaw_rate: x[2],
            heading: x[3],
            north_position: x[4],
            east_position: x[5],
            rudder_angle: x[6],
            wave_elevation_integral: x[7],
            wave_elevation_response: x[8],
        }
    }

    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|x| x.is_finite())
    }
}

/// Everything the right-hand side needs besides the state and the held inputs, in
/// dimensional form for one scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ManoeuvringModel {
    pub coefficients: MmgCoefficients,
    /// L [m].
    pub length: f64,
    /// 1/2 rho L d [kg/m].
    pub force_scale: f64,
    /// m, mx, my [kg].
    pub mass: f64,
    pub added_mass_x: f64,
    pub added_mass_y: f64,
    /// xG [m].
    pub centre_of_gravity: f64,
    /// IzG + xG^2 m + Jz [kg m^2].
    pub yaw_inertia: f64,
    pub rudder: RudderGeometry,
    /// n [1/s], > 0.
    pub propeller_speed: f64,
    pub steering_gear: SteeringGear,
    pub waves: LinearWaveModel,
    /// w(t) = wave_yaw_gain y_w [rad/s^2 per m].
    pub wave_yaw_gain: f64,
    /// chi [rad], the direction the waves travel towards.
    pub wave_direction: f64,
}

impl ManoeuvringModel {
    /// X, Y, N [N, N, N m] at midship (eq. 5).
    #[inline(always)]
    pub fn forces(&self, state: &MotionState) -> [f64; 3] {
        let c = &self.coefficients;
        let k = Kinematics::of(
            state.surge_velocity,
            state.sway_velocity,
            state.yaw_rate,
            self.length,
        );
        let [xh, yh, nh] = hull_force_coefficients(c, &k);
        let dynamic = self.force_scale * k.speed * k.speed;
        let p = propeller(
            c,
            &k,
            self.propeller_speed,
            self.rudder.propeller_diameter,
            self.rudder.density,
        );
        let [xr, yr, nr] = rudder_forces(
            c,
            &self.rudder,
            &k,
            &p,
            self.propeller_speed,
            state.rudder_angle,
        );
        [
            dynamic * xh + xr + p.surge_force,
            dynamic * yh + yr,
            dynamic * self.length * nh + nr,
        ]
    }

    /// u', vm', r' of eq. 4 (the sway and yaw lines solved together), plus w(t).
    #[inline(always)]
    pub fn accelerations(&self, state: &MotionState, wave_yaw_acceleration: f64) -> [f64; 3] {
        let [x, y, n] = self.forces(state);
        let (u, v, r) = (state.surge_velocity, state.sway_velocity, state.yaw_rate);
        let (m, xg_m) = (self.mass, self.centre_of_gravity * self.mass);
        let (mx, my, iz) = (
            m + self.added_mass_x,
            m + self.added_mass_y,
            self.yaw_inertia,
        );
        let surge = (x + my * v * r + xg_m * r * r) / mx;
        let a = y - mx * u * r;
        let b = n - xg_m * u * r;
        let determinant = my * iz - xg_m * xg_m;
        let sway = (iz * a - xg_m * b) / determinant;
        let yaw = (my * b - xg_m * a) / determinant;
        [surge, sway, yaw + wave_yaw_acceleration]
    }

    /// The derivative with the wave output y_w given (the wave states' rates are 0).
    #[inline(always)]
    fn ship_derivative(&self, state: &MotionState, rudder_command: f64, y_w: f64) -> MotionState {
        let [du, dv, dr] = self.accelerations(state, self.wave_yaw_gain * y_w);
        let (sin, cos) = state.heading.sin_cos();
        let (u, v) = (state.surge_velocity, state.sway_velocity);
        MotionState {
            surge_velocity: du,
            sway_velocity: dv,
            yaw_rate: dr,
            heading: state.yaw_rate,
            north_position: u * cos - v * sin,
            east_position: u * sin + v * cos,
            rudder_angle: self
                .steering_gear
                .rudder_rate(rudder_command, state.rudder_angle),
            wave_elevation_integral: 0.0,
            wave_elevation_response: 0.0,
        }
    }

    /// The whole derivative in the linear model's sea, white-noise sample n held.
    #[inline(always)]
    pub fn derivative(&self, state: &MotionState, rudder_command: f64, noise: f64) -> MotionState {
        let (d1, d2) = self.waves.derivative(
            state.wave_elevation_integral,
            state.wave_elevation_response,
            noise,
        );
        MotionState {
            wave_elevation_integral: d1,
            wave_elevation_response: d2,
            ..self.ship_derivative(state, rudder_command, state.wave_elevation_response)
        }
    }

    /// The state after an RK4 step, with the stops.
    #[inline(always)]
    fn limited(&self, x: [f64; STATES]) -> MotionState {
        let mut next = MotionState::from_array(x);
        next.rudder_angle = self.steering_gear.limit_angle(next.rudder_angle);
        next
    }
}

impl Hull for ManoeuvringModel {
    type State = MotionState;

    /// One classic RK4 step in the linear model's sea (or calm water), then the stops.
    fn runge_kutta_step(&self, state: &MotionState, rudder_command: f64, noise: f64, step: f64) -> MotionState {
        self.limited(runge_kutta(&state.to_array(), step, |x, _| {
            self.derivative(&MotionState::from_array(*x), rudder_command, noise).to_array()
        }))
    }

    /// One RK4 step in a sea given as y_w at the start, middle and end of the step
    /// (the harmonic sea); the wave states are left as they are.
    fn runge_kutta_step_in_sea(&self, state: &MotionState, rudder_command: f64, wave: WaveSamples, step: f64) -> MotionState {
        self.limited(runge_kutta(&state.to_array(), step, |x, stage| {
            self.ship_derivative(&MotionState::from_array(*x), rudder_command, wave.at(stage)).to_array()
        }))
    }

    /// The velocity along the waves at the heading predicted for the middle of the
    /// step, psi + r step / 2.
    fn along_wave_speed(&self, state: &MotionState, step: f64) -> f64 {
        along_wave_speed(state, state.heading + 0.5 * step * state.yaw_rate, self.wave_direction)
    }

    fn wave_elevation_response(state: &MotionState) -> f64 {
        state.wave_elevation_response
    }

    fn with_wave_elevation_response(state: MotionState, wave_elevation_response: f64) -> MotionState {
        MotionState { wave_elevation_response, ..state }
    }

    fn is_finite(state: &MotionState) -> bool {
        state.is_finite()
    }
}

/// The ship's velocity along the waves' direction chi at heading psi,
/// u cos(psi - chi) - vm sin(psi - chi) [m/s].
pub fn along_wave_speed(state: &MotionState, heading: f64, wave_direction: f64) -> f64 {
    let (sin, cos) = (heading - wave_direction).sin_cos();
    state.surge_velocity * cos - state.sway_velocity * sin
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ship::Kvlcc2Ship;

    fn full_scale() -> ManoeuvringModel {
        let ship = Kvlcc2Ship::new();
        crate::parameters::model(ship.parameters(), ship.calculated())
    }

    /// The accelerations satisfy the three lines of eq. 4 multiplied back (a residual,
    /// not the solve again), in a turn with drift and a rudder angle; w(t) is a yaw
    /// acceleration added to r' alone.
    #[test]
    fn the_accelerations_satisfy_the_equations_of_motion() {
        let model = full_scale();
        let state = MotionState {
            surge_velocity: 6.5,
            sway_velocity: -0.6,
            yaw_rate: 0.004,
            rudder_angle: 0.35,
            ..MotionState::default()
        };
        let [x, y, n] = model.forces(&state);
        let [du, dv, dr] = model.accelerations(&state, 0.0);
        let (u, v, r) = (state.surge_velocity, state.sway_velocity, state.yaw_rate);
        let m = model.mass;
        let (mx, my) = (m + model.added_mass_x, m + model.added_mass_y);
        let xg_m = model.centre_of_gravity * m;
        let surge = mx * du - my * v * r - xg_m * r * r - x;
        let sway = my * dv + mx * u * r + xg_m * dr - y;
        let yaw = model.yaw_inertia * dr + xg_m * (dv + u * r) - n;
        // Each line to rounding of its largest term.
        let largest = |terms: &[f64]| terms.iter().fold(0.0f64, |a, t| a.max(t.abs()));
        assert!(surge.abs() < 1e-12 * largest(&[mx * du, my * v * r, x]), "{surge}");
        assert!(sway.abs() < 1e-12 * largest(&[my * dv, mx * u * r, xg_m * dr, y]), "{sway}");
        assert!(yaw.abs() < 1e-12 * largest(&[model.yaw_inertia * dr, xg_m * u * r, n]), "{yaw}");
        // The centre of gravity's coupling is there and not negligible at this rounding.
        assert!(xg_m * r * r > 1e-6 * x.abs() && xg_m * dr.abs() > 1e-6 * y.abs());
        let [du_w, dv_w, dr_w] = model.accelerations(&state, 1e-4);
        assert_eq!((du_w, dv_w), (du, dv));
        assert!((dr_w - dr - 1e-4).abs() < 1e-16, "{}", dr_w - dr);
    }

    /// The position moves with the velocity over ground: speed U = |(u, vm)|, course
    /// psi + atan2(vm, u) (the heading less the drift angle); psi' = r.
    #[test]
    fn the_position_moves_along_the_course_at_the_speed() {
        let model = full_scale();
        for heading in [0.0, 0.5, 2.0, -2.8] {
            let state = MotionState {
                surge_velocity: 6.0,
                sway_velocity: -0.5,
                yaw_rate: 0.003,
                heading,
                ..MotionState::default()
            };
            let rate = model.ship_derivative(&state, 0.0, 0.0);
            let over_ground = rate.north_position.hypot(rate.east_position);
            assert!((over_ground - 6.0f64.hypot(0.5)).abs() < 1e-14, "{heading}: {over_ground}");
            let course = rate.east_position.atan2(rate.north_position);
            let expected = heading + (-0.5f64).atan2(6.0);
            let error = (course - expected + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
            assert!(error.abs() < 1e-14, "{heading}: course {course} vs {expected}");
            assert_eq!(rate.heading, 0.003);
        }
    }

    /// In the linear model's sea the wave states follow eq. 10 of ship-waves:
    /// x_w1' = x_w2 (= y_w), x_w2' = -wp^2 x_w1 - 2 lambda wp x_w2 + Kw n, and y_w
    /// drives the yaw through w(t) = waveYawGain y_w.
    #[test]
    fn the_wave_states_follow_the_linear_model() {
        let model = ManoeuvringModel {
            waves: LinearWaveModel::for_sea(7.0, 0.2567),
            wave_yaw_gain: 1e-4,
            ..full_scale()
        };
        let w = model.waves;
        assert!(w.peak_frequency > 0.0 && w.gain > 0.0);
        let state = MotionState {
            surge_velocity: 6.0,
            wave_elevation_integral: 0.1,
            wave_elevation_response: 0.3,
            ..MotionState::default()
        };
        let rate = model.derivative(&state, 0.0, 2.0);
        assert_eq!(rate.wave_elevation_integral, 0.3);
        let expected = -w.peak_frequency.powi(2) * 0.1 - 2.0 * 0.2567 * w.peak_frequency * 0.3 + w.gain * 2.0;
        assert!((rate.wave_elevation_response - expected).abs() < 1e-15, "{}", rate.wave_elevation_response);
        let calm = model.derivative(&MotionState { wave_elevation_response: 0.0, ..state }, 0.0, 2.0);
        assert!((rate.yaw_rate - calm.yaw_rate - 1e-4 * 0.3).abs() < 1e-16);
    }
}
