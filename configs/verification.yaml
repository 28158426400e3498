# Verification: textbook examples computed live and compared with their published values.
# Build with `reportgen build configs/verification.yaml --strict`: a failing check exits 1.
title: Verification of reportgen against published solutions
subtitle: Textbook examples computed live, with a pass mark
abstract: |
  Each case below solves a problem whose answer is published, and the report compares the computed
  values with the published ones in a table with a pass mark. The tolerances are stated next to each
  comparison: the printed digits for closed forms, and 0.2 % of the peak for step-by-step methods at
  a hundredth of the natural period.
units: {mass: kip·s²/in, length: in, time: s, force: kip}
time: {end: 1.0, dt: 0.01}
chapters:
  - title: One degree of freedom
    intro: |
      Chopra's examples 5.1 to 5.4 (Chopra 2017, ch. 5): an oscillator with $m = 0.2533$ kip·s²/in,
      $k = 10$ kips/in ($T_n = 1$ s) and $\zeta = 0.05$ under a half-sine pulse $p(t) = 10\sin(\pi t/0.6)$
      kips for $0 \le t \le 0.6$ s, from rest. The published "theoretical" solution is the exact response;
      the step-by-step methods are compared with it at $\Delta t = 0.01$ s.
    cases:
      - id: chopra-5-1-closed-form
        title: Example 5.1, the exact response in closed form
        system: {type: sdof, m: 0.2533, k: 10, zeta: 0.05}
        loading: {type: pulse, shape: half_sine, amplitude: 10, duration: 0.6}
        time: {dt: 0.1}
        method: closed_form
        plots: [load, displacement]
        checks:
          - quantity: u
            at: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
            expected: [0.0328, 0.2332, 0.6487, 1.1605, 1.5241, 1.4814, 0.9245, 0.0593, -0.7751, -1.2718]
            tolerance: 1.5e-4
            source: "Chopra (2017), Table E5.1, theoretical u [in] (four printed decimals)"
      - id: chopra-5-1-methods
        title: Examples 5.1 to 5.4 by the exact piecewise-linear solution, central difference and Newmark
        description: |
          The same problem by each step-by-step method at $\Delta t = 0.01$ s. The exact solution is exact
          for a load linear between samples; the half-sine is curved, so it is sampled finer than the grid
          until the estimated error is below $10^{-8}$ of the peak (the method line says how finely).
        system: {type: sdof, m: 0.2533, k: 10, zeta: 0.05}
        loading: {type: pulse, shape: half_sine, amplitude: 10, duration: 0.6}
        sweep:
          method: [exact, central_difference, newmark, newmark]
          newmark: [null, null, average, linear]
        labels: [exact (piecewise linear), central difference, Newmark average acceleration,
                 Newmark linear acceleration]
        checks:
          - quantity: u
            at: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
            expected: [0.0328, 0.2332, 0.6487, 1.1605, 1.5241, 1.4814, 0.9245, 0.0593, -0.7751, -1.2718]
            tolerance: 5.0e-4
            run: 1
            source: "Chopra (2017), Table E5.1, theoretical u [in]"
          - quantity: u
            at: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
            expected: [0.0328, 0.2332, 0.6487, 1.1605, 1.5241, 1.4814, 0.9245, 0.0593, -0.7751, -1.2718]
            tolerance: 2.5e-3
            run: 2
            source: "Chopra (2017), Table E5.1, theoretical u [in]"
          - quantity: u
            at: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
            expected: [0.0328, 0.2332, 0.6487, 1.1605, 1.5241, 1.4814, 0.9245, 0.0593, -0.7751, -1.2718]
            tolerance: 2.5e-3
            run: 3
            source: "Chopra (2017), Table E5.1, theoretical u [in]"
          - quantity: u
            at: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
            expected: [0.0328, 0.2332, 0.6487, 1.1605, 1.5241, 1.4814, 0.9245, 0.0593, -0.7751, -1.2718]
            tolerance: 2.5e-3
            run: 4
            source: "Chopra (2017), Table E5.1, theoretical u [in]"
      - id: undamped-resonance
        title: Undamped resonance grows linearly
        description: |
          $p_0\sin\omega_n t$ on an undamped oscillator at rest: $u = \frac{p_0}{2k}(\sin\omega_n t -
          \omega_n t\cos\omega_n t)$ (Chopra eq. 3.1.13), so at $t = jT_n$ the displacement is
          $-\pi j\,p_0/k$. Here $m = k = 1$, $p_0 = 1$.
        system: {type: sdof, m: 1, k: 1}
        loading: {type: harmonic, amplitude: 1, ratio: 1}
        time: {end: 31.41592653589793, dt: 0.06283185307179587}
        checks:
          - quantity: u
            at: [6.283185307179586, 12.566370614359172, 18.84955592153876, 25.132741228718345, 31.41592653589793]
            expected: [-3.141592653589793, -6.283185307179586, -9.42477796076938, -12.566370614359172,
                       -15.707963267948966]
            tolerance: 1.0e-9
            relative: true
            source: "Chopra (2017), eq. 3.1.13"
      - id: amplification-at-resonance
        title: Dynamic amplification at resonance
        description: At $r = 1$, $R_d = 1/(2\zeta)$ and the phase is 90° (Chopra eq. 3.2.11-3.2.12).
        analysis: frequency_response
        system: {type: sdof, m: 1, k: 1}
        ratios: {start: 0, stop: 2, count: 201}
        zeta: [0.05, 0.1, 0.2]
        checks:
          - {quantity: amplification_0.05, at: [1.0], expected: [10.0], tolerance: 1.0e-12, relative: true,
             source: "Chopra (2017), eq. 3.2.11"}
          - {quantity: amplification_0.2, at: [1.0], expected: [2.5], tolerance: 1.0e-12, relative: true,
             source: "Chopra (2017), eq. 3.2.11"}
          - {quantity: phase_0.1, at: [1.0], expected: [90.0], tolerance: 1.0e-12, source: "Chopra (2017), eq. 3.2.12"}
      - id: rectangular-shock
        title: Shock spectrum of the undamped rectangular pulse
        description: $u_0/u_{st} = 2\sin(\pi t_d/T_n)$ for $t_d/T_n \le 1/2$ and 2 beyond (Chopra eq. 4.7.4).
        analysis: shock_spectrum
        system: {type: sdof, m: 1, k: 1}
        loading: {type: pulse, shape: rectangular, amplitude: 1, duration: 1}
        duration_ratios: {start: 0.05, stop: 2, count: 40}
        checks:
          - quantity: peak_ratio
            at: [0.1, 0.25, 0.5, 1.0, 2.0]
            expected: [0.6180339887498949, 1.4142135623730951, 2.0, 2.0, 2.0]
            tolerance: 1.0e-9
            relative: true
            source: "Chopra (2017), eq. 4.7.4-4.7.5"
      - id: half-sine-shock
        title: Shock spectrum of the undamped half-sine pulse
        description: |
          In the free-vibration phase $u_0/u_{st} = \frac{4 t_d/T_n}{1 - 4(t_d/T_n)^2}\cos(\pi t_d/T_n)$
          and $\pi/2$ at $t_d/T_n = 1/2$ (Chopra sec. 4.8).
        analysis: shock_spectrum
        system: {type: sdof, m: 1, k: 1}
        loading: {type: pulse, shape: half_sine, amplitude: 1, duration: 1}
        duration_ratios: {start: 0.05, stop: 2, count: 40}
        checks:
          - quantity: peak_ratio
            at: [0.1, 0.25, 0.5]
            expected: [0.39627354843776553, 0.9428090415820634, 1.5707963267948966]
            tolerance: 1.0e-9
            relative: true
            source: "Chopra (2017), eq. 4.8.6"

  - title: Many degrees of freedom
    intro: |
      The two-storey shear frame of Chopra's chapter 10 with $m_1 = 2m$, $m_2 = m$, $k_1 = 2k$, $k_2 = k$ has
      $\omega_1 = \sqrt{k/2m}$, $\omega_2 = \sqrt{2k/m}$ and shapes $\phi_1 \propto [1/2, 1]$,
      $\phi_2 \propto [-1, 1]$. With $m = 1$ and $k = 1000$: $\omega_1 = 22.3607$ rad/s, $\omega_2 = 44.7214$
      rad/s; mass-normalised, $\phi_1 = [0.408248, 0.816497]$ and $\phi_2 = \pm[0.57735, -0.57735]$.
    cases:
      - id: two-storey-frame
        title: Natural modes of the two-storey shear frame
        analysis: modal
        system: {type: shear_building, masses: [2, 1], stiffnesses: [2000, 1000]}
        checks:
          - {quantity: omega, at: [1, 2], expected: [22.360679774997898, 44.721359549995796], tolerance: 1.0e-12,
             relative: true, source: "Chopra (2017), ch. 10, two-storey shear frame"}
          - {quantity: phi_1, at: [1, 2], expected: [0.408248290463863, 0.5773502691896258], tolerance: 1.0e-12,
             source: "the same shapes, mass-normalised, largest component positive"}
          - {quantity: phi_2, at: [1, 2], expected: [0.816496580927726, -0.5773502691896258], tolerance: 1.0e-12,
             source: "the same shapes, mass-normalised, largest component positive"}
          - {quantity: effective_mass, at: [1, 2], expected: [2.6666666666666665, 0.3333333333333333],
             tolerance: 1.0e-12, relative: true, source: "Gamma_j² with Gamma_j = phi_j^T M 1"}
  - title: The general solver against independent references
    intro: |
      The solution for loads linear between samples is exact only if the solver takes the load as it
      is. These cases put it where that is hardest: a table whose breakpoints fall between the grid's
      samples, a table that ends on a sample, curved loads on a system whose damping is not classical,
      and the spectrum of a broadband record. Each is compared with a solution that shares no code with
      reportgen: scipy's DOP853 integrator at a relative tolerance of $10^{-12}$, integrated between the
      load's breakpoints, and `scipy.signal.lsim` on at least 4,000 samples per period
      (`configs/data/make_exactness_references.py` makes the inputs and the references). The pass mark
      is $10^{-8}$ of the peak for histories and 0.1 % for spectral ordinates.
    cases:
      - id: offgrid-spike
        title: A 1000 kip spike between two grid samples
        description: |
          The table rises from 0 at 0.105 s to 1000 kips at 0.11 s and falls back to 0 at 0.115 s; the
          grid's step is 0.01 s, so two of the three breakpoints lie between its samples. The solution
          takes sub-steps that put every breakpoint on a sample.
        system: {type: sdof, m: 1, k: 400, zeta: 0.02}
        loading: {type: table, file: data/offgrid_spike.csv}
        method: exact
        plots: [displacement]
        overlays: [{file: data/reference_offgrid_spike.csv, columns: [t, u], label: DOP853}]
        checks:
          - quantity: u
            at: [0.2, 0.4, 0.6, 0.8, 1.0]
            expected: [0.234726144147, -0.103598809757, -0.074883865438, 0.178732983924, -0.152078988071]
            tolerance: 2.4e-09
            source: "scipy DOP853, rtol 1e-12, between the table's breakpoints"
      - id: table-end
        title: A table that ends on a grid sample
        description: |
          A ramp to 10 kips over 0.5 s, the table's last row. After it the load is zero: it drops at
          0.5 s, which the solution takes as a step, whatever the grid's step.
        system: {type: sdof, m: 1, k: 400, zeta: 0.02}
        loading: {type: table, file: data/table_end.csv}
        method: exact
        plots: [load, displacement]
        overlays: [{file: data/reference_table_end.csv, columns: [t, u], label: DOP853}]
        checks:
          - quantity: u
            at: [0.2, 0.4, 0.6, 0.8, 1.0]
            expected: [0.0115838922662, 0.0177808193353, -0.00620203387852, 0.0208982790427, -0.0199579174656]
            tolerance: 2.6e-10
            source: "scipy DOP853, rtol 1e-12, between the table's breakpoints"
      - id: smooth-loads
        title: A formula and a harmonic force, non-classical damping
        description: |
          The force $3\cos 2t$ on the second mass of a two-mass system with a damping matrix that is not
          classical, given once as a formula and once as a harmonic load. The formula is sampled finer
          until the estimated error is below $10^{-8}$ of the peak; the harmonic load is solved in closed
          form by the complex modes of the state matrix.
        system: {type: mdof, M: [2, 1], K: [[600, -200], [-200, 200]], damping: {type: matrix, C: [[3.0, -0.2], [-0.2, 0.1]]}}
        loading: {loads: {2: {type: expression, expr: "3*cos(2*t)"}}}
        sweep:
          loading: [{loads: {2: {type: expression, expr: "3*cos(2*t)"}}},
                    {loads: {2: {type: harmonic, amplitude: 3, omega: 2, function: cos}}}]
        labels: [formula, harmonic]
        plots: [displacement]
        overlays: [{file: data/reference_smooth.csv, columns: [t, u1, u2], label: DOP853}]
        checks:
          - quantity: u1
            at: [0.2, 0.4, 0.6, 0.8, 1.0]
            expected: [0.00954316612421, 0.011920898216, -0.00430535717182, -0.000707966519079, 0.00468312486749]
            tolerance: 1.8e-10
            source: "scipy DOP853, rtol 1e-12"
          - quantity: u2
            at: [0.2, 0.4, 0.6, 0.8, 1.0]
            expected: [0.0316898293129, 0.0287332249345, -0.0103870396715, 0.00370415761582, 0.00359846152445]
            tolerance: 3.7e-10
            source: "scipy DOP853, rtol 1e-12"
      - id: white-noise-spectrum
        title: The spectrum of white noise, peaks between samples
        description: |
          2,000 samples of white noise at 0.005 s, in m/s² (so the ordinates are in m, m/s and m/s²).
          Under a broadband record the velocity and the total acceleration peak between samples; the
          spectrum reads those peaks.
        analysis: response_spectrum
        loading: {type: ground, file: data/white_noise.csv, units: m/s2}
        periods: [0.05, 0.1, 0.15, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0]
        zeta: [0.05]
        report_periods: [0.1, 0.2, 0.5, 1.0]
        plots: [spectrum]
        checks:
          - quantity: Sd_0.05
            at: [0.1, 0.2, 0.5, 1.0]
            expected: [0.00108832044, 0.00279285441, 0.00785685966, 0.0247085142]
            tolerance: 1.0e-3
            relative: true
            source: "scipy.signal.lsim, >= 4000 samples per period"
          - quantity: Sv_0.05
            at: [0.1, 0.2, 0.5, 1.0]
            expected: [0.0677652795, 0.0946018455, 0.100935711, 0.145295021]
            tolerance: 1.0e-3
            relative: true
            source: "scipy.signal.lsim, >= 4000 samples per period"
          - quantity: Sa_0.05
            at: [0.1, 0.2, 0.5, 1.0]
            expected: [4.31609374, 2.77115371, 1.25104939, 0.986394269]
            tolerance: 1.0e-3
            relative: true
            source: "scipy.signal.lsim, >= 4000 samples per period"
references:
  - "Chopra, A. K. Dynamics of Structures: Theory and Applications to Earthquake Engineering, 5th ed. Pearson, 2017."
