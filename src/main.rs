use fibernet::numeric::uniaxial::{solve_uniaxial, UniaxialInput};
use fibernet::{Kernel, PaperLaw};
fn main() {
    let law = PaperLaw::new(0.05, 0.3).unwrap();
    for x in [1e-6, 0.1, 0.5, 0.9, 0.99, 0.999, 0.9999, 0.99999] {
        let p = solve_uniaxial(&law, Kernel::Virial, UniaxialInput::Reduced(x)).unwrap();
        println!("{x} lx={:.12e} lnlx={:.15e} nu={:.15} fb={:.15} sig={:.6e} et={:.6e}", p.lambda_x, p.ln_lambda_x, p.nu, p.fb, p.sigma_zz, p.e_tangent);
    }
    println!("nu_c(0.05) = {:.15}", fibernet::analytic::small_strain::nu_c(0.05).unwrap());
    println!("e0(0.05) = {:.15}", fibernet::analytic::small_strain::e0_zz(0.05).unwrap());
}
