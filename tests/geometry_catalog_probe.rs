use tankdyn::geometry::catalog;
#[test]
fn probe() {
    for n in catalog::names() {
        let t = std::time::Instant::now();
        let e = catalog::entry(n).unwrap();
        let s = &e.section;
        print!("{n:14} cg {:.4} (pr {:.3}) per {:.4} (pr {:?}) area {:.5} W {:.4} H {:.4} t {:?}", s.centroid().z, e.row.printed_cg_height, s.perimeter(), e.row.printed_perimeter, s.area(), s.width(), s.height(), t.elapsed());
        if let Some(r) = &e.reconstruction {
            print!(" ang {:?} max {:.2e} best {}/{}", r.params.angles.map(|a| (a.to_degrees()*100.0).round()/100.0), r.max_abs_residual, r.starts_at_best, r.starts);
            for x in &r.residuals { print!(" [{} {:.2e}]", x.name, x.residual); }
        }
        println!();
    }
}
