schema_version: 1
fluid: MixtureOil
doc: >
  Oil with entrained free air, a homogeneous gas-liquid mixture whose density
  and bulk modulus fall steeply below a few bar. This is the oil model of
  PUMP_MODEL.md section 1 (seed Eq. 1-2): isothermal, constant liquid
  bulk modulus, ideal-gas air, no surface tension, constant gas mass fraction
  y (no release or re-dissolution, no vapour cavitation). The specific volume
  is the mass-weighted sum of the two phases (Eq. 1), v = (1 - y) v_L + y v_G,
  with a linear liquid density rho_L = rho_L0 [1 + (p - p_0)/B_0] and the ideal
  gas v_G = R_G T_G / p (Eq. 2):
  v(p) = R_G T_G y / p + (1 - y) / (rho_L0 [1 + (p - p_0)/B_0]), rho = 1/v.
  The continuity equations need dp/drho = -v^2 / (dv/dp) (section 1), and the
  tangent bulk modulus is B_eff = rho dp/drho. The free gas makes the mixture
  very soft at low pressure (B_eff = 12.7 MPa at 1 bar against 1.6 GPa for the
  liquid with y = 1e-5, T_G = 320 K); with y = 0 it is the linear-density
  liquid, B_eff = B_0 + p - p_0. Every function is evaluated at
  max(p, p_floor): the gas term makes rho -> 0 as p -> 0 so physical pressures
  stay positive, and the floor only protects the solver in trial steps.
  The orifice velocity of seed Eq. 4 (the generalised Bernoulli equation
  c dc = -v dp integrated from the stagnation pressure p_t to the throat
  pressure p_s) is the fluid function orifice_velocity; it is written as
  c = sqrt(2 (p_t - p_s) vbar) with vbar = mean_specific_volume(p_t, p_s),
  the mean of v over [p_s, p_t], which is algebraically identical to Eq. 4 and
  stays finite (with a finite derivative) when p_t = p_s. The orifice parts
  use vbar directly so that their regularised flow has a smooth Jacobian
  (section 2). Defaults: ISO VG 46 mineral oil at about 47-50 C, section 11.1.
parameters:
  liquid_density: {unit: kg/m^3, default: 860 kg/m^3, min: 1, doc: 'liquid density rho_L0 at the reference pressure (section 11.1)'}
  reference_pressure: {unit: Pa, default: 1 bar, min: 0, doc: 'reference pressure p_0 of the linear liquid density (Eq. 2)'}
  liquid_bulk_modulus: {unit: Pa, default: 1.6 GPa, min: 1e6, doc: 'isothermal tangent bulk modulus B_0 of the gas-free liquid'}
  gas_mass_fraction: {unit: 1, default: 1e-5, min: 0, max: 0.01, doc: 'mass of free gas per mass of mixture, y (1e-5 is about 0.8 % gas by volume at 1 bar, 320 K); 0 gives the pure liquid'}
  gas_constant: {unit: J/(kg*K), default: 287, min: 1, doc: 'specific gas constant R_G of the free gas (air)'}
  gas_temperature: {unit: K, default: 320 K, min: 1, doc: 'temperature T_G of the isothermal gas (seed Fig. 1)'}
  pressure_floor: {unit: Pa, default: 2 kPa, min: 1, doc: 'numerical floor p_floor: every function is evaluated at max(p, p_floor) (section 1)'}
functions:
  floored_pressure:
    args: [p]
    expr: max(p, pressure_floor)
    unit: Pa
    doc: the pressure at which the properties are evaluated, max(p, p_floor)
  liquid_rho:
    args: [p]
    expr: liquid_density * (1 + (fluid.floored_pressure(p) - reference_pressure) / liquid_bulk_modulus)
    unit: kg/m^3
    doc: density of the gas-free liquid, rho_L0 [1 + (p - p_0)/B_0]
  specific_volume:
    args: [p]
    expr: >
      gas_constant * gas_temperature * gas_mass_fraction / fluid.floored_pressure(p)
      + (1 - gas_mass_fraction) / fluid.liquid_rho(p)
    unit: m^3/kg
    doc: specific volume v(p) of the mixture (seed Eq. 2)
  rho:
    args: [p]
    expr: 1 / fluid.specific_volume(p)
    unit: kg/m^3
    doc: density of the mixture at absolute pressure p, 1/v(p)
  dp_drho:
    args: [p]
    expr: >
      fluid.specific_volume(p)**2 * fluid.floored_pressure(p)**2 * fluid.liquid_rho(p)**2
      / (gas_constant * gas_temperature * gas_mass_fraction * fluid.liquid_rho(p)**2
      + (1 - gas_mass_fraction) * liquid_density / liquid_bulk_modulus * fluid.floored_pressure(p)**2)
    unit: Pa*m^3/kg
    doc: >
      derivative of pressure with respect to density, used by every continuity
      equation: -v^2/(dv/dp) with
      -dv/dp = R_G T_G y / p^2 + (1 - y) rho_L0 / (B_0 rho_L^2) (section 1),
      written with numerator and denominator multiplied by p^2 rho_L^2
  effective_bulk_modulus:
    args: [p]
    expr: fluid.rho(p) * fluid.dp_drho(p)
    unit: Pa
    doc: isothermal tangent bulk modulus of the mixture, B_eff = rho dp/drho = -v/(dv/dp)
  gas_volume_fraction:
    args: [p]
    expr: gas_constant * gas_temperature * gas_mass_fraction / (fluid.floored_pressure(p) * fluid.specific_volume(p))
    unit: 1
    doc: volume of free gas per volume of mixture, y v_G / v (the last row of the table of section 1)
  inverse_log_mean:
    args: [a, b]
    expr: >
      (1 - (max(a, b) - min(a, b)) / min(a, b) * (1 / 2 - (max(a, b) - min(a, b)) / min(a, b)
      * (1 / 3 - (max(a, b) - min(a, b)) / (4 * min(a, b))))) / min(a, b)
      if max(a, b) - min(a, b) < 1e-3 * min(a, b) else
      log(max(a, b) / min(a, b)) / max(max(a, b) - min(a, b), 1e-3 * min(a, b))
    unit: 1/Pa
    doc: >
      log(a/b)/(a - b) for positive a, b: the inverse of their logarithmic mean,
      the mean of 1/x over the interval between them (symmetric in a and b).
      With u = |a - b|/min(a, b), it is (1 - u/2 + u^2/3 - u^3/4)/min(a, b)
      when u < 1e-3 (truncation error below 1e-12 relative), so that it is
      finite, with a finite slope, at a = b. The denominator of the logarithmic
      branch is bounded away from 0 as well, because the generated code may
      evaluate shared subexpressions of both branches.
  mean_specific_volume:
    args: [p_high, p_low]
    expr: >
      (1 - gas_mass_fraction) * liquid_bulk_modulus / liquid_density
      * fluid.inverse_log_mean(liquid_bulk_modulus - reference_pressure + fluid.floored_pressure(p_high),
      liquid_bulk_modulus - reference_pressure + fluid.floored_pressure(p_low))
      + gas_constant * gas_temperature * gas_mass_fraction
      * fluid.inverse_log_mean(fluid.floored_pressure(p_high), fluid.floored_pressure(p_low))
    unit: m^3/kg
    doc: >
      mean specific volume over [p_low, p_high], the integral of v dp divided by
      (p_high - p_low); equal to v(p) when p_high = p_low. 2 (p_t - p_s) times
      it is the bracket of seed Eq. 4.
  orifice_velocity:
    args: [p_t, p_s]
    expr: sqrt(2 * max(fluid.floored_pressure(p_t) - fluid.floored_pressure(p_s), 0) * fluid.mean_specific_volume(p_t, p_s))
    unit: m/s
    doc: >
      ideal throat velocity c(p_t, p_s) of seed Eq. 4 for stagnation pressure
      p_t and throat pressure p_s,
      sqrt(2 [B_0/rho_L0 (1 - y) ln((B_0 - p_0 + p_t)/(B_0 - p_0 + p_s)) + R_G T_G y ln(p_t/p_s)]);
      0 when p_t <= p_s. Its slope is infinite at p_t = p_s; the orifice parts
      therefore use mean_specific_volume with the regularisation of section 2.
