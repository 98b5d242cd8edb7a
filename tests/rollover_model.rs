//! Static roll-plane model: physics checks (thesis ch. 3; vehicle.md "Exact checks").
use std::f64::consts::PI;
use tankdyn::geometry::{Section, Segment, Vec2};
use tankdyn::rollover::*;

fn circle(r: f64) -> Section {
    Section::from_segments(vec![Segment::circular_arc(Vec2::new(0.0, r), r, -PI / 2.0, 2.0 * PI)], true).unwrap()
}

#[test]
fn smoke_print() {
    let p = VehicleParams::default();
    let s = circle(1.015);
    for fill in [0.3, 0.5, 0.8, 1.0] {
        let r = threshold(&p, &s, fill, LoadMode::ConstantLoad, CargoModel::Liquid, Loading::SteadyTurn).unwrap();
        println!("fill {fill}: thr {:.4} g at roll {:.3} deg, {:?}, pts {}, newton {} lifts {:?}", r.threshold_g, r.threshold_trailer_roll.to_degrees(), r.termination, r.history.len(), r.newton_iterations, r.lift_offs);
    }
}

#[test]
fn debug_path() {
    let p = VehicleParams::default();
    let s = circle(1.015);
    let r = threshold(&p, &s, 0.5, LoadMode::ConstantLoad, CargoModel::Liquid, Loading::SteadyTurn).unwrap();
    for pt in r.history.iter().rev().take(6) {
        println!("th3 {:.4} a {:.4} ts {:?} tu {:?} loads {:?} springs {:?} 5w {:.0} fr {:.0}", pt.trailer_roll.to_degrees(), pt.lateral_accel_g, pt.sprung_roll.map(|v| (v.to_degrees()*1000.0).round()/1000.0), pt.unsprung_roll.map(|v| (v.to_degrees()*1000.0).round()/1000.0), pt.tire_loads.iter().map(|l| l.iter().map(|v| v.round()).collect::<Vec<_>>()).collect::<Vec<_>>(), pt.spring_forces, pt.fifth_wheel_torque, pt.frame_torque);
    }
}
