//! DEGAS integration-test guidance oracle (`reference/degas-oracles/integration-test/
//! daa_guidance.csv`, 181 × 283; avoidance.md §2.3–2.4, §7.3): the recorded 1 Hz states of
//! the mitigated run through the noncoop DAIDALUS configuration, the code mapping and DEGAS's
//! processGuidance must reproduce every element.

use seebeseen::daa::guidance::{GUIDANCE_LEN, degas_codes, process, to_units};
use seebeseen::daa::{Evaluation, TrafficState, UserState, conf_file, si};
use seebeseen::units::degas::{FT_PER_NMI, FTPS_PER_KT};

use crate::util::reference;

fn columns(header: &str) -> std::collections::HashMap<String, usize> {
    header.split(',').enumerate().map(|(i, c)| (c.trim().to_string(), i)).collect()
}

#[test]
fn degas_integration_guidance_has_zero_mismatches() {
    let Some(dir) = reference::dir() else { return };
    let cfg = conf_file::read(&dir.join("daidalus-v2.0.1/DEGAS_noncoop.conf")).unwrap();
    let traj = std::fs::read_to_string(dir.join("degas-oracles/integration-test/mitigated_trajectories.csv")).unwrap();
    let guid = std::fs::read_to_string(dir.join("degas-oracles/integration-test/daa_guidance.csv")).unwrap();
    let mut tl = traj.lines();
    let col = columns(tl.next().unwrap());
    let rows: Vec<Vec<f64>> =
        tl.map(|l| l.split(',').map(|x| x.trim().parse::<f64>().unwrap_or(f64::NAN)).collect()).collect();
    let mut gl = guid.lines();
    gl.next();
    let get = |r: &Vec<f64>, name: &str| r[col[name]];
    let (mut mismatches, mut total) = (0usize, 0usize);
    let mut first_bad = Vec::new();
    for (k, line) in gl.enumerate() {
        let want: Vec<f64> = line.split(',').skip(1).map(|x| x.trim().parse().unwrap()).collect();
        assert_eq!(want.len(), GUIDANCE_LEN);
        let r = &rows[10 * k];
        let (oe, on, oh) = (get(r, "own_east_ft"), get(r, "own_north_ft"), get(r, "own_up_ft"));
        let own_u = UserState {
            sx_nmi: 0.0,
            sy_nmi: 0.0,
            sz_ft: oh,
            vx_kt: get(r, "own_Edot_ftps") / FTPS_PER_KT,
            vy_kt: get(r, "own_Ndot_ftps") / FTPS_PER_KT,
            vz_fpm: 60.0 * get(r, "own_hdot_ftps"),
        };
        let int_u = UserState {
            sx_nmi: (get(r, "int_east_ft") - oe) / FT_PER_NMI,
            sy_nmi: (get(r, "int_north_ft") - on) / FT_PER_NMI,
            sz_ft: get(r, "int_up_ft"),
            vx_kt: get(r, "int_Edot_ftps") / FTPS_PER_KT,
            vy_kt: get(r, "int_Ndot_ftps") / FTPS_PER_KT,
            vz_fpm: 60.0 * get(r, "int_hdot_ftps"),
        };
        let e = Evaluation::new(&cfg, 1, TrafficState::from_user(&own_u), TrafficState::from_user(&int_u)).unwrap();
        let hd = e.hdir_bands();
        let al = e.alt_bands();
        let trk = own_u.vx_kt.atan2(own_u.vy_kt).to_degrees().rem_euclid(360.0);
        let codes = degas_codes(&to_units(&hd.bands, si::DEG), &to_units(&al.bands, si::FT), trk, own_u.sz_ft);
        let g = process(&codes, false, hd.preferred_up);
        let bad = g.iter().zip(&want).filter(|(a, b)| a != b).count();
        if bad > 0 && first_bad.len() < 5 {
            first_bad.push((k, bad));
        }
        mismatches += bad;
        total += GUIDANCE_LEN;
    }
    println!("daa_guidance.csv: {mismatches} mismatches of {total} elements; first rows (t_s, n) {first_bad:?}");
    assert_eq!(total, 181 * GUIDANCE_LEN);
    assert_eq!(mismatches, 0);
}
