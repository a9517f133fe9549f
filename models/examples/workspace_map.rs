//! Condition number κ(J) over the nominal workspace of the default delta (physics.md §2.1, §2.6):
//! the cylinder r ≤ 0.30 m, z ∈ [−0.95, −0.55] m. Each cell is the largest κ over the polar
//! angle at that (r, z); the maximum (physics.md: ≈ 4.38 at r = 0.30, z = −0.95) closes the list.
//!
//! `cargo run -p models --example workspace_map`

use models::delta::DeltaParams;
use nalgebra::Vector3;
use std::error::Error;
use std::f64::consts::PI;

const RADII: usize = 7; // 0, 0.05, …, 0.30 m
const HEIGHTS: usize = 9; // −0.95, −0.90, …, −0.55 m
const ANGLES: usize = 72; // every 5°

fn main() -> Result<(), Box<dyn Error>> {
    let delta = DeltaParams::default().validate()?;
    let mut worst = (0.0f64, Vector3::zeros());
    let mut flagged = 0usize;

    print!("{:>8} |", "z \\ r");
    for k in 0..RADII {
        print!(" {:>6.2}", 0.05 * k as f64);
    }
    println!("\n{}", "-".repeat(10 + 7 * RADII));
    for row in 0..HEIGHTS {
        let z = -0.95 + 0.05 * row as f64;
        print!("{z:>8.2} |");
        for k in 0..RADII {
            let r = 0.05 * k as f64;
            let mut cell_max = 0.0f64;
            for step in 0..ANGLES {
                let angle = 2.0 * PI * step as f64 / ANGLES as f64;
                let position = Vector3::new(r * angle.cos(), r * angle.sin(), z);
                let theta = delta.ik(&position)?;
                let singularity = delta.singularity(&theta, &position)?;
                if singularity.refuses_motion() {
                    flagged += 1;
                }
                cell_max = cell_max.max(singularity.kappa);
                if singularity.kappa > worst.0 {
                    worst = (singularity.kappa, position);
                }
            }
            print!(" {cell_max:>6.3}");
        }
        println!();
    }
    let (kappa, at) = worst;
    println!(
        "\nmax kappa = {kappa:.4} at P = ({:.3}, {:.3}, {:.3}) m, r = {:.3} m (physics.md §2.6: about 4.38 at r = 0.30, z = -0.95)",
        at.x,
        at.y,
        at.z,
        at.xy().norm()
    );
    println!(
        "{flagged} of {} samples flagged (singular or kappa > {})",
        RADII * HEIGHTS * ANGLES,
        delta.params().condition_limit
    );
    Ok(())
}
