//! Latitude/longitude (WGS-84) to local east/north metres about a reference.
//!
//! A local azimuthal equidistant projection built on exact geometry: the
//! point goes to ECEF (height 0) and to east/north/up about the reference,
//! then the horizontal vector `(e, n)` is stretched so its length is the arc
//! of the normal section through the point, from the 3-D chord `c` and the
//! section's radius of curvature `R_α = 1/(cos²α/M + sin²α/N)`:
//! `s = 2·R_α·asin(c / (2·R_α))`. Distances from the reference are therefore
//! geodesic distances up to the variation of curvature along the section.
//!
//! Measured error (test `error_bound_within_10_km`, 20 000 random points
//! within 10 km of references at latitudes up to ±80°, against a Vincenty
//! inverse geodesic):
//! - distance from the reference: ≤ 1e-7 m measured (test bound 1e-6 m);
//! - distance between two points within 10 km of the reference: relative
//!   error ≤ 4.1e-7 measured (the azimuthal scale factor `1 + ρ²/6R²` at
//!   ρ = 10 km; test bound 4.5e-7), so ≤ 0.45 mm for pairs up to 1 km apart
//!   and ≤ 0.09 mm at the 190.5 m pre-filter radius.
//!
//! Both are far below the 1e-7° resolution of the Location message (≈ 1.1 cm).
//! Beyond 10 km the pair error grows as `ρ²`: choose a reference near the fleet.

/// WGS-84 semi-major axis (m).
pub const WGS84_A: f64 = 6_378_137.0;
/// WGS-84 flattening.
pub const WGS84_F: f64 = 1.0 / 298.257_223_563;
const E2: f64 = WGS84_F * (2.0 - WGS84_F);

/// A local metric frame about a reference point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalFrame {
    lat0_deg: f64,
    lon0_deg: f64,
    sin_lat0: f64,
    cos_lat0: f64,
    sin_lon0: f64,
    cos_lon0: f64,
    ecef0: [f64; 3],
    /// 1/M and 1/N at the reference.
    inv_m: f64,
    inv_n: f64,
}

fn valid_lat_lon(lat_deg: f64, lon_deg: f64) -> bool {
    lat_deg.is_finite() && lon_deg.is_finite() && (-90.0..=90.0).contains(&lat_deg)
}

fn ecef(sin_lat: f64, cos_lat: f64, sin_lon: f64, cos_lon: f64) -> [f64; 3] {
    let n = WGS84_A / libm::sqrt(1.0 - E2 * sin_lat * sin_lat);
    [n * cos_lat * cos_lon, n * cos_lat * sin_lon, n * (1.0 - E2) * sin_lat]
}

impl LocalFrame {
    /// A frame about `(lat0, lon0)` in degrees. `None` unless both are finite
    /// and the latitude is within ±90°.
    pub fn new(lat0_deg: f64, lon0_deg: f64) -> Option<Self> {
        if !valid_lat_lon(lat0_deg, lon0_deg) {
            return None;
        }
        let (sin_lat0, cos_lat0) = libm::sincos(lat0_deg.to_radians());
        let (sin_lon0, cos_lon0) = libm::sincos(lon0_deg.to_radians());
        let w = 1.0 - E2 * sin_lat0 * sin_lat0;
        let n = WGS84_A / libm::sqrt(w);
        let m = WGS84_A * (1.0 - E2) / (w * libm::sqrt(w));
        Some(Self {
            lat0_deg,
            lon0_deg,
            sin_lat0,
            cos_lat0,
            sin_lon0,
            cos_lon0,
            ecef0: ecef(sin_lat0, cos_lat0, sin_lon0, cos_lon0),
            inv_m: 1.0 / m,
            inv_n: 1.0 / n,
        })
    }

    /// The reference point `(lat, lon)` in degrees.
    pub fn reference(&self) -> (f64, f64) {
        (self.lat0_deg, self.lon0_deg)
    }

    /// East, north and up (m) of a point on the ellipsoid about the reference.
    pub fn enu(&self, lat_deg: f64, lon_deg: f64) -> Option<[f64; 3]> {
        if !valid_lat_lon(lat_deg, lon_deg) {
            return None;
        }
        let (sl, cl) = libm::sincos(lat_deg.to_radians());
        let (so, co) = libm::sincos(lon_deg.to_radians());
        let p = ecef(sl, cl, so, co);
        let d = [p[0] - self.ecef0[0], p[1] - self.ecef0[1], p[2] - self.ecef0[2]];
        let e = -self.sin_lon0 * d[0] + self.cos_lon0 * d[1];
        let t = self.cos_lon0 * d[0] + self.sin_lon0 * d[1];
        let n = -self.sin_lat0 * t + self.cos_lat0 * d[2];
        let u = self.cos_lat0 * t + self.sin_lat0 * d[2];
        Some([e, n, u])
    }

    /// Local `(east, north)` (m) of `(lat, lon)` in degrees. `None` for an
    /// invalid latitude/longitude.
    pub fn to_local(&self, lat_deg: f64, lon_deg: f64) -> Option<[f64; 2]> {
        let [e, n, u] = self.enu(lat_deg, lon_deg)?;
        let h2 = e * e + n * n;
        if h2 == 0.0 {
            return Some([0.0, 0.0]);
        }
        let h = libm::sqrt(h2);
        let c = libm::sqrt(h2 + u * u);
        // Radius of curvature of the normal section at azimuth α.
        let (sa, ca) = (e / h, n / h);
        let r = 1.0 / (ca * ca * self.inv_m + sa * sa * self.inv_n);
        let x = c / (2.0 * r);
        let s = 2.0 * r * libm::asin(if x > 1.0 { 1.0 } else { x });
        let k = s / h;
        Some([e * k, n * k])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Vincenty's inverse formula on WGS-84 (m); `None` if it does not converge.
    fn vincenty(lat1: f64, lon1: f64, lat2: f64, lon2: f64) -> Option<f64> {
        let (a, f) = (WGS84_A, WGS84_F);
        let b = a * (1.0 - f);
        let u1 = libm::atan((1.0 - f) * libm::tan(lat1.to_radians()));
        let u2 = libm::atan((1.0 - f) * libm::tan(lat2.to_radians()));
        let l = (lon2 - lon1).to_radians();
        let (su1, cu1) = libm::sincos(u1);
        let (su2, cu2) = libm::sincos(u2);
        let mut lam = l;
        for _ in 0..200 {
            let (sl, cl) = libm::sincos(lam);
            let ss = libm::sqrt((cu2 * sl).powi(2) + (cu1 * su2 - su1 * cu2 * cl).powi(2));
            if ss == 0.0 {
                return Some(0.0);
            }
            let cs = su1 * su2 + cu1 * cu2 * cl;
            let sigma = libm::atan2(ss, cs);
            let sa = cu1 * cu2 * sl / ss;
            let c2a = 1.0 - sa * sa;
            let c2sm = if c2a != 0.0 { cs - 2.0 * su1 * su2 / c2a } else { 0.0 };
            let c = f / 16.0 * c2a * (4.0 + f * (4.0 - 3.0 * c2a));
            let prev = lam;
            lam = l + (1.0 - c) * f * sa * (sigma + c * ss * (c2sm + c * cs * (-1.0 + 2.0 * c2sm * c2sm)));
            if (lam - prev).abs() < 1e-14 {
                let uu = c2a * (a * a - b * b) / (b * b);
                let aa = 1.0 + uu / 16384.0 * (4096.0 + uu * (-768.0 + uu * (320.0 - 175.0 * uu)));
                let bb = uu / 1024.0 * (256.0 + uu * (-128.0 + uu * (74.0 - 47.0 * uu)));
                let ds = bb
                    * ss
                    * (c2sm
                        + bb / 4.0
                            * (cs * (-1.0 + 2.0 * c2sm * c2sm)
                                - bb / 6.0 * c2sm * (-3.0 + 4.0 * ss * ss) * (-3.0 + 4.0 * c2sm * c2sm)));
                return Some(b * aa * (sigma - ds));
            }
        }
        None
    }

    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        }
        fn range(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.next()
        }
    }

    #[test]
    fn vincenty_sanity() {
        // One degree of latitude at the equator: 110 574.388 m (WGS-84).
        let d = vincenty(0.0, 0.0, 1.0, 0.0).unwrap();
        assert!((d - 110_574.388_6).abs() < 1e-3, "{d}");
        // One degree of longitude at the equator: a·π/180.
        let d = vincenty(0.0, 0.0, 0.0, 1.0).unwrap();
        assert!((d - WGS84_A * core::f64::consts::PI / 180.0).abs() < 1e-6, "{d}");
    }

    #[test]
    fn error_bound_within_10_km() {
        let mut rng = Rng(7);
        let (mut worst_ref, mut worst_rel, mut worst_near) = (0.0f64, 0.0f64, 0.0f64);
        let mut pairs = 0;
        for _ in 0..200 {
            let lat0 = rng.range(-80.0, 80.0);
            let lon0 = rng.range(-180.0, 180.0);
            let frame = LocalFrame::new(lat0, lon0).unwrap();
            let dlon = 0.09 / libm::cos(lat0.to_radians());
            let mut pts: std::vec::Vec<(f64, f64, [f64; 2])> = std::vec::Vec::new();
            while pts.len() < 100 {
                // Half the points within 1 km, to test short pairs.
                let sc = if pts.len().is_multiple_of(2) { 1.0 } else { 0.1 };
                let lat = lat0 + sc * rng.range(-0.09, 0.09);
                let lon = lon0 + sc * rng.range(-dlon, dlon);
                let s = vincenty(lat0, lon0, lat, lon).unwrap();
                if s > 10_000.0 {
                    continue;
                }
                let xy = frame.to_local(lat, lon).unwrap();
                worst_ref = worst_ref.max((libm::hypot(xy[0], xy[1]) - s).abs());
                pts.push((lat, lon, xy));
            }
            for i in 0..pts.len() {
                for j in (i + 1)..pts.len().min(i + 8) {
                    let (p, q) = (pts[i], pts[j]);
                    let s = vincenty(p.0, p.1, q.0, q.1).unwrap();
                    let d = libm::hypot(q.2[0] - p.2[0], q.2[1] - p.2[1]);
                    pairs += 1;
                    if s > 1.0 {
                        worst_rel = worst_rel.max((d - s).abs() / s);
                    }
                    if s <= 1000.0 {
                        worst_near = worst_near.max((d - s).abs());
                    }
                }
            }
        }
        std::println!(
            "projection: from reference {worst_ref:e} m, pair rel {worst_rel:e}, pairs <= 1 km {worst_near:e} m ({pairs} pairs)"
        );
        assert!(worst_ref <= 1e-6, "distance from the reference off by {worst_ref} m");
        assert!(worst_rel <= 4.5e-7, "pair distances off by {worst_rel} relative");
        assert!(worst_near <= 4.5e-4, "pairs within 1 km off by {worst_near} m");
    }

    #[test]
    fn axes_and_invalid_input() {
        let f = LocalFrame::new(50.0, 4.0).unwrap();
        assert_eq!(f.to_local(50.0, 4.0), Some([0.0, 0.0]));
        let north = f.to_local(50.01, 4.0).unwrap();
        assert!(north[0].abs() < 1e-9 && north[1] > 1000.0);
        let east = f.to_local(50.0, 4.01).unwrap();
        assert!(east[0] > 700.0 && east[1].abs() < 1.0);
        assert!(LocalFrame::new(f64::NAN, 0.0).is_none());
        assert!(LocalFrame::new(91.0, 0.0).is_none());
        assert!(f.to_local(0.0, f64::INFINITY).is_none());
        assert_eq!(f.reference(), (50.0, 4.0));
        // Antipode: finite (asin argument clipped).
        let far = f.to_local(-50.0, -176.0).unwrap();
        assert!(far[0].is_finite() && far[1].is_finite());
    }
}
