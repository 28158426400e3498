# The original project report "Dynamic analysis of SDoF & MDoF systems subjected to sinusoidal,
# step & ramp loading using MATLAB", rebuilt as a reportgen study: every study of its chapters
# 2 to 6, computed with correct mathematics, plus the response-spectrum chapter its abstract
# promises. Build it with `make report` (or `reportgen build configs/seed_report.yaml`).
title: Dynamic analysis of SDoF and MDoF systems subjected to sinusoidal, step and ramp loading
subtitle: Free and forced vibration of single- and multi-degree-of-freedom systems, rebuilt from the MATLAB project report
authors: [Siddharth Narayan Bhardwaj, Neha Gupta, Pankaj Chaudhary]
institution: Jaypee University of Information Technology, Department of Civil Engineering
abstract: |
  Structural dynamics studies structures under loads that vary with time. Where the time variation of
  the load is fully known the analysis is *deterministic*: it gives a time history of the displacements,
  from which member forces follow, and the peak values usually govern design. This report analyses
  single-degree-of-freedom (SDoF) systems in free vibration for every damping regime, under harmonic,
  step, ramp, impulsive and tabulated loads, and multi-degree-of-freedom (MDoF) systems in free and
  forced vibration by modal superposition, ending with a general n-degree-of-freedom solver. It closes
  with impulsive loads and the response spectrum, the design tool the original abstract introduces.

  Every figure of the original MATLAB report is recomputed from this study file; where the original
  listings were wrong (see the appendix "Notes on the original listings") the correct solution is shown.
units: {mass: kg, length: m, time: s, force: N}
time: {start: 0, end: 10, dt: 0.01}

chapters:
  - title: Introduction
    intro: |
      #### What is dynamics?
      Dynamics is the branch of mechanics concerned with forces and their effect on motion, as opposed to
      kinematics, which describes motion without reference to its causes. Its laws are Newton's: with no net
      force a body keeps its velocity; the rate of change of momentum equals the net force,
      $d\mathbf{P}/dt = \mathbf{F}_{net}$; and action and reaction are equal and opposite. They hold in an
      inertial frame of reference. Motion may be linear (force, mass, displacement, velocity, acceleration,
      momentum) or rotational (torque, moment of inertia, angle, angular velocity and momentum).

      #### Dynamic problems and dynamic loads
      A load is *static* when its magnitude, direction and position stay constant or change slowly; it is
      *dynamic* when they change quickly, or when it is applied or removed suddenly. Two things set a dynamic
      problem apart: the response varies with time, so a succession of solutions is needed over the time of
      interest, and inertial forces become a significant part of the loads. Typical problems are structures
      under earthquake ground motion, bridges and tall buildings in turbulent wind, vehicles on rough roads
      and blast pressures on buildings.

      A *prescribed* load is known in time, however irregular: periodic (harmonic, such as rotating
      machinery; or other periodic loads made of several harmonics) or non-periodic (impulsive, such as a
      blast, or general, such as an earthquake record). A *random* load is known only statistically, and its
      analysis (random vibration) is non-deterministic. This report treats prescribed loads.

      #### Equation of motion
      A single degree of freedom (SDoF) is a lumped mass $m$ on a massless structure of stiffness $k$ with a
      viscous damper $c$; a one-storey shear frame and a mass-spring-damper are the same system. The forces
      on the mass are the inertia force $f_I = m\ddot{u}$, the spring force $f_S = ku$ and the damping force
      $f_D = c\dot{u}$, so that under an applied force $p(t)$

      $$
      m\ddot{u} + c\dot{u} + ku = p(t)
      $$

      #### Vibration
      *Free* vibration follows an initial disturbance with no applied force, at the system's natural
      frequencies; *forced* vibration follows an applied force, and when a harmonic force's frequency
      approaches a natural frequency the system resonates. Damping has little effect on the natural
      frequencies but limits the amplitude at resonance. All bodies with mass and elasticity can vibrate,
      and every real system is damped to some degree; this report assumes linear viscous damping, which
      keeps the equation of motion linear.

  - title: Single degree of freedom systems
    intro: |
      The classic single-degree-of-freedom system is the mass-spring-damper: a rigid mass $m$ moving along
      one axis, restrained by a linear spring ($f_S = ku$) and a linear viscous damper ($f_D = c\dot{u}$).
      The free-vibration studies use the original's system, $m = 100$ kg and $k = 1000$ N/m
      ($\omega_n = 3.162$ rad/s, $T_n = 1.987$ s), for the four damping ratios $\zeta = 0, 0.1, 1, 1.5$
      (undamped, under-, critically and over-damped).
    cases:
      - id: sdof-free-u0
        title: Free vibration from an initial displacement, u(0) = 1 m, v(0) = 0
        description: |
          The original's figure 2.5.1 (and 2.3.3). Without damping the mass oscillates for ever at
          $\omega_n$; at $\zeta = 0.1$ the amplitude decays; at $\zeta = 1$ it returns to rest without
          oscillating, fastest; at $\zeta = 1.5$ it also creeps back without oscillating, but more slowly.
        system: {type: sdof, m: 100, k: 1000, zeta: 0}
        initial: {u0: 1.0, v0: 0.0}
        sweep: {system.zeta: [0, 0.1, 1.0, 1.5]}
        labels: ["ζ = 0 (undamped)", "ζ = 0.1 (under-damped)", "ζ = 1 (critical)", "ζ = 1.5 (over-damped)"]
        plots: [displacement, velocity, energy]
      - id: sdof-free-v0
        title: Free vibration from an initial velocity, u(0) = 0, v(0) = 1 m/s
        description: The original's figure 2.5.2.
        system: {type: sdof, m: 100, k: 1000}
        initial: {u0: 0.0, v0: 1.0}
        sweep: {system.zeta: [0, 0.1, 1.0, 1.5]}
        labels: ["ζ = 0 (undamped)", "ζ = 0.1 (under-damped)", "ζ = 1 (critical)", "ζ = 1.5 (over-damped)"]
        plots: [displacement, phase_portrait]
      - id: sdof-free-u0-v0
        title: Free vibration from u(0) = 1 m and v(0) = 1 m/s
        description: The original's figure 2.5.3.
        system: {type: sdof, m: 100, k: 1000}
        initial: {u0: 1.0, v0: 1.0}
        sweep: {system.zeta: [0, 0.1, 1.0, 1.5]}
        labels: ["ζ = 0 (undamped)", "ζ = 0.1 (under-damped)", "ζ = 1 (critical)", "ζ = 1.5 (over-damped)"]
        layout: stack
      - id: sdof-harmonic-undamped
        title: Undamped response to a harmonic force, ω/ωn = 0.2
        description: |
          The original's figure 2.6.1 (Chopra's figure 3.1.1): $p(t) = p_0\sin\omega t$ with $p_0 = 1000$ N,
          $\omega/\omega_n = 0.2$, $u(0) = 0$ and $\dot{u}(0) = \omega_n p_0/k = 3.162$ m/s. The transient part
          oscillates at $\omega_n$ for ever, riding on the steady state at $\omega$.
        system: {type: sdof, m: 100, k: 1000}
        initial: {u0: 0.0, v0: 3.16227766016838}
        loading: {type: harmonic, amplitude: 1000, ratio: 0.2}
        time: {end: 30}
        plots: [load, displacement, decomposition]
      - id: sdof-harmonic-damped
        title: Damped response to a harmonic force, ω/ωn = 0.2, ζ = 0.05
        description: |
          The original's figure 2.6.2: the same force on the system with 5 % damping. The transient decays
          and the response settles to the steady state of amplitude $(p_0/k) R_d$.
        system: {type: sdof, m: 100, k: 1000, zeta: 0.05}
        initial: {u0: 0.0, v0: 3.16227766016838}
        loading: {type: harmonic, amplitude: 1000, ratio: 0.2}
        time: {end: 30}
        plots: [displacement, decomposition]
      - id: sdof-resonance
        title: Harmonic force at resonance, ω = ωn
        description: |
          Not in the original. At $\omega = \omega_n$ an undamped system's response grows linearly in time,
          $u_p = -\frac{p_0}{2k}\omega_n t\cos\omega_n t$; with damping it is bounded by
          $u_0 = (p_0/k)/(2\zeta)$.
        system: {type: sdof, m: 100, k: 1000}
        loading: {type: harmonic, amplitude: 1000, ratio: 1.0}
        time: {end: 30}
        sweep: {system.zeta: [0, 0.05, 0.2]}
        plots: [displacement]
      - id: sdof-frequency-response
        title: Dynamic amplification and phase against frequency ratio
        description: |
          Not in the original: the steady-state amplitude over the static deflection, and the phase lag,
          for several damping ratios.
        analysis: frequency_response
        system: {type: sdof, m: 100, k: 1000}
        ratios: {start: 0, stop: 3, count: 601}
        zeta: [0, 0.05, 0.1, 0.2, 0.5, 0.7071, 1.0]
      - id: sdof-sine-duration
        title: A sine force of finite duration
        description: |
          The original's forced-vibration listing with a sine force $\sin\bar{\omega}t$ of duration $T_d$
          (here $\bar\omega = 2$ rad/s, $T_d = 6$ s, $p_0 = 1000$ N, $\zeta = 0.05$): free vibration follows once
          the force stops. The original convolved the force with the impulse response but scaled the result
          by $\omega_n^2$ and plotted twice the duration; here the response is the closed form.
        system: {type: sdof, m: 100, k: 1000, zeta: 0.05}
        loading: {type: harmonic, amplitude: 1000, omega: 2.0, duration: 6.0}
        time: {end: 20}
        plots: [load, displacement]
      - id: sdof-excel-load
        title: A tabulated load read from an Excel workbook
        description: |
          The original read a load history from `Load_data.xlsx` (time and force on Sheet1). The same file is
          read here; the load is linear between its samples and the response is exact for it. A half-sine
          impulse of 1000 N over 1.5 s is followed by a 600 N plateau from 3 s to 5 s.
        system: {type: sdof, m: 100, k: 1000, zeta: 0.05}
        loading: {type: table, file: data/Load_data.xlsx, sheet: Sheet1, columns: ["time [s]", "force [N]"]}
        time: {end: 15}
        plots: [load, displacement, acceleration]

  - title: Step response of a SDoF system
    intro: |
      A force applied suddenly and then held is a step. The studies use the original's system with unit
      mass, $\omega_n = 12$ rad/s ($k = 144$ N/m), $\zeta = 0.05$ and the force applied at $t_0 = 2$ s,
      varying in turn the force, the natural frequency and the damping. The original drew the three
      responses of each study into the same subplot; here each has its own axes.
    cases:
      - id: step-forces
        title: Step response for three force magnitudes
        description: "The original's figure 3.4.1: $F_0 = 5, 10, 15$ N. The response scales with the force."
        system: {type: sdof, m: 1, wn: 12, zeta: 0.05}
        loading: {type: step, amplitude: 5, t0: 2}
        sweep: {loading.amplitude: [5, 10, 15]}
        layout: stack
      - id: step-frequencies
        title: Step response for three natural frequencies
        description: |
          The original's figure 3.4.2: $\omega_n = 6, 12, 24$ rad/s with $F_0 = 5$ N. A stiffer system
          deflects less ($u_{st} = F_0/k$) and oscillates faster.
        system: {type: sdof, m: 1, wn: 12, zeta: 0.05}
        loading: {type: step, amplitude: 5, t0: 2}
        sweep: {system.wn: [6, 12, 24]}
        layout: stack
      - id: step-damping
        title: Step response for three levels of damping
        description: |
          The original's figure 3.4.3: $\zeta = 0.05, 0.3, 1$ with $F_0 = 5$ N. The overshoot over $u_{st}$
          falls with damping and vanishes at critical damping (the original's formula holds for
          $\zeta < 1$ only; the closed form used here holds for every $\zeta$).
        system: {type: sdof, m: 1, wn: 12, zeta: 0.05}
        loading: {type: step, amplitude: 5, t0: 2}
        sweep: {system.zeta: [0.05, 0.3, 1.0]}
        layout: stack

  - title: Response of a SDoF system to ramp input
    intro: |
      A force that rises at a steady rate $f_0$ and levels off at $t_e$ is a ramp. The studies use the
      original's system with unit mass, $\omega_n = 5$ rad/s, $\zeta = 0.05$ and $t_e = 4$ s.
    cases:
      - id: ramp-rates
        title: Ramp response for three rates of loading
        description: |
          The original's figure 4.4.1: $f_0 = 1, 2, 3$ N/s, held at $f_0 t_e$ after 4 s. The displacement
          follows the load with a small oscillation during the rise and oscillates about the static
          deflection after it.
        system: {type: sdof, m: 1, wn: 5, zeta: 0.05}
        loading: {type: ramp, rate: 1, rise_time: 4}
        sweep: {loading.rate: [1, 2, 3]}
        plots: [load, displacement]
        layout: stack
      - id: ramp-zoom
        title: The first seconds of the ramp response
        description: |
          The original's figure 4.4.2: the same responses over the first 4 s, showing that the system does
          oscillate about the static solution $f_0(t - 2\zeta/\omega_n)/k$ during the rise.
        system: {type: sdof, m: 1, wn: 5, zeta: 0.05}
        loading: {type: ramp, rate: 1, rise_time: 4}
        sweep: {loading.rate: [1, 2, 3]}
        time: {end: 4}
        plots: [displacement, velocity]

  - title: Multi degree of freedom systems
    intro: |
      The simplest many-degree-of-freedom system is two masses joined to each other and to walls at both
      ends by springs $k_1$, $k_2$, $k_3$. The base system has $m_1 = 1$ kg, $m_2 = 2$ kg and
      $k_1 = k_2 = k_3 = 100$ N/m and starts from $\mathbf{u}(0) = [1, 1]$ m at rest. The variants change one
      thing at a time, as the original did.
    cases:
      - id: mdof-modes
        title: Natural modes of the two-DoF oscillator
        analysis: modal
        system: {type: chain, masses: [1, 2], springs: [100, 100, 100]}
      - id: mdof-free-base
        title: Undamped free vibration from u(0) = [1, 1]
        description: The original's figure 5.5.1.
        system: {type: chain, masses: [1, 2], springs: [100, 100, 100]}
        initial: {u0: [1, 1]}
      - id: mdof-free-swapped
        title: Undamped free vibration with the masses interchanged
        description: "The original's figure 5.5.2: $m_1 = 2$ kg, $m_2 = 1$ kg."
        system: {type: chain, masses: [2, 1], springs: [100, 100, 100]}
        initial: {u0: [1, 1]}
      - id: mdof-free-heavier
        title: Undamped free vibration with heavier masses
        description: "The original's figure 5.5.3: $m_1 = 2$ kg, $m_2 = 4$ kg; the frequencies fall by $\\sqrt{2}$."
        system: {type: chain, masses: [2, 4], springs: [100, 100, 100]}
        initial: {u0: [1, 1]}
      - id: mdof-free-softer
        title: Undamped free vibration with reduced stiffness
        description: "The original's figure 5.5.4: $k_1 = k_2 = k_3 = 50$ N/m."
        system: {type: chain, masses: [1, 2], springs: [50, 50, 50]}
        initial: {u0: [1, 1]}
      - id: mdof-damped-modal
        title: Damped free vibration with 5 % damping in both modes
        description: |
          The original's figure 5.8.1. Each *mode* decays at $e^{-\zeta_j\omega_j t}$ and oscillates at its own
          damped frequency $\omega_{Dj}$; the original's listing instead decayed each degree of freedom and
          kept the undamped frequencies (see the appendix).
        system: {type: chain, masses: [1, 2], springs: [100, 100, 100], damping: {type: modal, zeta: 0.05}}
        initial: {u0: [1, 1]}
        plots: [displacement, energy]
      - id: mdof-damped-velocity
        title: Damped free vibration after adding an initial velocity
        description: "The original's figure 5.8.2: $\\dot{\\mathbf{u}}(0) = [0, 5]$ m/s as well."
        system: {type: chain, masses: [1, 2], springs: [100, 100, 100], damping: {type: modal, zeta: 0.05}}
        initial: {u0: [1, 1], v0: [0, 5]}
      - id: mdof-damped-displacement
        title: Damped free vibration from a different initial displacement
        description: |
          The original's figure 5.8.3: $\mathbf{u}(0) = [1, -1]$ m, close to the second mode, which then
          dominates.
        system: {type: chain, masses: [1, 2], springs: [100, 100, 100], damping: {type: modal, zeta: 0.05}}
        initial: {u0: [1, -1]}
      - id: mdof-damped-ratios
        title: Damped free vibration with different modal damping ratios
        description: |
          The original's figure 5.8.4: $\zeta_1 = 0.02$ and $\zeta_2 = 0.2$. The second mode dies out within a
          few cycles and the first remains. Dashed: what the original listing computes (each degree of
          freedom decayed at one mode's rate, undamped frequencies; see the appendix), which damps the
          second mass far too fast and the first too slowly.
        system: {type: chain, masses: [1, 2], springs: [100, 100, 100], damping: {type: modal, zeta: [0.02, 0.2]}}
        initial: {u0: [1, -1]}
        overlays:
          - {file: data/original_listing_5_7.csv, columns: [t, x1, x2], label: "original listing 5.7 (wrong)"}
      - id: mdof-damped-rayleigh
        title: Damping given by C = Cm M + Ck K
        description: |
          The original's second way of giving damping, $[c] = C_m[M] + C_k[K]$, here with $C_m = 0.2$ 1/s and
          $C_k = 0.002$ s; the modal ratios are $\zeta_j = \frac12(C_m/\omega_j + C_k\omega_j)$.
        system: {type: chain, masses: [1, 2], springs: [100, 100, 100], damping: {type: rayleigh, a0: 0.2, a1: 0.002}}
        initial: {u0: [1, 1]}
      - id: mdof-rayleigh-modes
        title: Rayleigh damping fitted to 5 % at both modes
        analysis: modal
        system: {type: chain, masses: [1, 2], springs: [100, 100, 100], damping: {type: rayleigh, zeta: 0.05, modes: [1, 2]}}

  - title: A universal vibration solver
    intro: |
      The original closed with a general solver for $n$ degrees of freedom: free vibration with a damping
      ratio per mode, and forced vibration with a formula for the force on each degree of freedom, which
      the original wrote into a generated MATLAB function and integrated with `ode45`. Here the same
      problems are solved by modal superposition (free) and by the exact solution for loads linear between
      samples (forced), with no code generated from the input: the formulas are parsed and checked by a
      safe evaluator.
    cases:
      - id: universal-modes
        title: Natural modes of a three-storey shear building
        analysis: modal
        system: {type: shear_building, masses: [2, 2, 1], stiffnesses: [600, 400, 200]}
      - id: universal-free
        title: Free vibration of n degrees of freedom with a damping ratio per mode
        description: |
          The original's figure 6.2: the three-storey building released from $\mathbf{u}(0) = [0.2, 0.5, 1]$
          with $\zeta = 0.02, 0.05, 0.1$ in its three modes.
        system: {type: shear_building, masses: [2, 2, 1], stiffnesses: [600, 400, 200],
                 damping: {type: modal, zeta: [0.02, 0.05, 0.1]}}
        initial: {u0: [0.2, 0.5, 1.0]}
        time: {end: 15}
      - id: universal-forced
        title: Forced vibration of n degrees of freedom with a formula per force
        description: |
          The original's figure 6.4: forces given as formulas, $F_1 = 3\cos 2t$ on the first floor and
          $F_3 = 2\sin(5t)\,e^{-0.1t}$ on the roof, 5 % Rayleigh damping at modes 1 and 3, starting at rest.
        system: {type: shear_building, masses: [2, 2, 1], stiffnesses: [600, 400, 200],
                 damping: {type: rayleigh, zeta: 0.05, modes: [1, 3]}}
        loading:
          loads:
            1: {type: expression, expr: "3*cos(2*t)"}
            3: {type: expression, expr: "2*sin(5*t)*exp(-0.1*t)"}
        time: {end: 20, dt: 0.005}
        plots: [load, displacement]

  - title: Impulsive loads and response spectra
    intro: |
      The original's abstract introduces impulsive loads, forces of large magnitude over a short time as
      from vehicles, cranes or blasts, and the response spectrum, "a very useful tool in design". This
      chapter computes both: the shock spectra of the classic pulses, and the response spectrum of a real
      accelerogram, the Kobe 1995 record at Nishi-Akashi (component 090, PEER NGA database), which also
      excites the building of the previous chapter.
    cases:
      - id: shock-undamped
        title: Shock spectra of the rectangular, half-sine and triangular pulses
        description: |
          Undamped; compare Chopra's figure 4.10.1. For short pulses ($t_d/T_n \ll 1$) the peak depends on
          the impulse only; for long ones it tends to 2 (rectangular) or about 1 (the gradual pulses).
        analysis: shock_spectrum
        system: {type: sdof, m: 1, k: 1}
        loading: {type: pulse, shape: rectangular, amplitude: 1, duration: 1}
        duration_ratios: {start: 0.02, stop: 3, count: 150}
        sweep: {loading.shape: [rectangular, half_sine, triangular]}
        labels: [rectangular, half-sine, triangular]
      - id: response-spectrum-kobe
        title: Response spectra of the Kobe 1995 Nishi-Akashi record
        analysis: response_spectrum
        loading: {type: ground, record: data/NIS090.AT2, units: g}
        periods: {start: 0.02, stop: 10, count: 200, spacing: log}
        zeta: [0, 0.02, 0.05, 0.1]
        report_periods: [0.1, 0.3, 0.5, 1.0, 2.0, 4.0]
        plots: [acceleration, spectrum, tripartite]
      - id: building-kobe
        title: The three-storey building under the Kobe record
        description: |
          Relative displacements of the floors and the total accelerations they feel, by modal superposition
          with 5 % modal damping, each mode solved exactly for the record linear between its samples.
        system: {type: shear_building, masses: [2, 2, 1], stiffnesses: [600, 400, 200],
                 damping: {type: modal, zeta: 0.05}}
        loading: {type: ground, record: data/NIS090.AT2, units: g}
        time: {end: 40.95, dt: 0.01}
        plots: [displacement, acceleration]

conclusions: |
  1. The free vibration of a single degree of freedom was computed in closed form for every damping
     regime, continuous across critical damping, and checked by its energy balance.
  2. Harmonic, step, ramp, impulsive and tabulated loads were solved in closed form or exactly for loads
     linear between samples; the transient and steady-state parts of the harmonic response were shown.
  3. Multi-degree-of-freedom systems were solved by modal superposition, with damping decaying each mode
     at its own rate, and by a general solver for any number of degrees of freedom and any formula loads.
  4. Shock spectra of pulses and the response spectrum of a recorded accelerogram complete the picture
     the original's abstract set out.
references:
  - "Chopra, A. K. Dynamics of Structures: Theory and Applications to Earthquake Engineering, 5th ed. Pearson, 2017."
  - "Clough, R. W. and Penzien, J. Dynamics of Structures, 3rd ed. Computers & Structures, 2003."
  - "Nigam, N. C. and Jennings, P. C. Calculation of response spectra from strong-motion earthquake records. Bulletin of the Seismological Society of America 59(2), 909-922, 1969."
  - "Van Loan, C. F. Computing integrals involving the matrix exponential. IEEE Transactions on Automatic Control 23(3), 395-404, 1978."
  - "Caughey, T. K. and O'Kelly, M. E. J. Classical normal modes in damped linear dynamic systems. Journal of Applied Mechanics 32, 583-588, 1965."
  - "Veletsos, A. S. and Ventura, C. E. Modal analysis of non-classically damped linear systems. Earthquake Engineering and Structural Dynamics 14, 217-243, 1986."
  - "PEER NGA Strong Motion Database: Kobe, Japan, 1995-01-16, station Nishi-Akashi, component 090 (NIS090.AT2)."
appendices:
  - title: Correspondence with the original figures
    body: |
      Each figure in the original's list of figures, by its original number, and the figure of this report
      that reproduces it. Figures 1.6 to 2.2 and 3.1, 5.1 to 5.3.2 and 5.6.1 to 5.6.3 of the original were
      sketches of loads and systems (lost in the text version); they are replaced by the equations of the
      theory sections.

      | Original | Original caption | This report |
      |---|---|---|
      | 1.6 | Prescribed dynamic loading | sketch; the load figures of chapters 2 to 4, e.g. @fig:sdof-excel-load |
      | 1.7 | Basic dynamic system | sketch; equation of motion in chapter 1 |
      | 1.8 | Simple harmonic motion | @fig:sdof-free-u0 (undamped run) |
      | 2.1, 2.2 | SDoF system; mass-spring-damper | sketches; @sec:sdof-free-u0 |
      | 2.3 | Undamped free vibration | @fig:sdof-free-u0 |
      | 2.3.3 | Free vibration of under-, critically and over-damped systems | @fig:sdof-free-u0 |
      | 2.5.1 | Undamped and damped, u(0) = 1, v(0) = 0 | @fig:sdof-free-u0 |
      | 2.5.2 | Under- and over-damped, u(0) = 0, v(0) = 1 | @fig:sdof-free-v0 |
      | 2.5.3 | u(0) = 1 and v(0) = 1 | @fig:sdof-free-u0-v0 |
      | 2.6.1 | Undamped response to harmonic force | @fig:sdof-harmonic-undamped:2, @fig:sdof-harmonic-undamped:3 |
      | 2.6.2 | Damped response to harmonic force | @fig:sdof-harmonic-damped, @fig:sdof-harmonic-damped:2 |
      | 2.7 (listing) | Forced vibration, Excel load or sine of given duration | @fig:sdof-excel-load:2, @fig:sdof-sine-duration:2 |
      | 3.1 | Step loading | sketch; @sec:step-forces |
      | 3.4.1 | Step response, three force magnitudes | @fig:step-forces |
      | 3.4.2 | Step response, three natural frequencies | @fig:step-frequencies |
      | 3.4.3 | Step response, three levels of damping | @fig:step-damping |
      | 4.4.1 | Ramp response, three rates of loading | @fig:ramp-rates:2 |
      | 4.4.2 | The first seconds of the ramp response | @fig:ramp-zoom |
      | 5.1 – 5.3.2 | Two-storey frame; two-DoF oscillator; free-body diagrams | sketches; @sec:mdof-modes, @fig:mdof-modes |
      | 5.5.1 | Response to initial displacement [1 1] | @fig:mdof-free-base |
      | 5.5.2 | After interchanging the masses | @fig:mdof-free-swapped |
      | 5.5.3 | With increased masses | @fig:mdof-free-heavier |
      | 5.5.4 | With reduced stiffness | @fig:mdof-free-softer |
      | 5.6.1 – 5.6.3 | Damped oscillators; free-body diagram | sketches; @sec:mdof-damped-modal |
      | 5.8.1 | Damped response of a 2-DoF system | @fig:mdof-damped-modal |
      | 5.8.2 | After adding initial velocity | @fig:mdof-damped-velocity |
      | 5.8.3 | Different initial displacement | @fig:mdof-damped-displacement |
      | 5.8.4 | Different modal damping ratios | @fig:mdof-damped-ratios |
      | 6.2 | Universal solver, free n-degree | @fig:universal-free |
      | 6.4 | Universal solver, forced n-degree | @fig:universal-forced:2 |

      Added here, with no counterpart in the original: the energy balances (@fig:sdof-free-u0:3,
      @fig:mdof-damped-modal:2), the transient and steady-state decomposition (@fig:sdof-harmonic-undamped:3),
      resonance (@fig:sdof-resonance), the frequency response (@fig:sdof-frequency-response), the
      Rayleigh-damping fit (@fig:mdof-rayleigh-modes:2), the mode shapes (@fig:mdof-modes, @fig:universal-modes)
      and all of the last chapter (@sec:shock-undamped, @sec:response-spectrum-kobe, @sec:building-kobe).
  - title: Notes on the original listings
    body: |
      The listings were damaged when the report was converted to text (quotes and transposes became dots);
      these notes judge their mathematics only.

      1. **Undamped free vibration (2.4).** The "undamped" case computes
         `exp(-zeta*wn*i)*(U0*cos(wn*i)+(V0+zeta*wn*U0)*sin(wd*i)/wn)`: it takes the sine of `wd`, the damped
         frequency left over from the previous (under-damped) case, while dividing by `wn`. With
         $\zeta = 0$ the correct motion is $u_0\cos\omega_n t + (v_0/\omega_n)\sin\omega_n t$
         (@fig:sdof-free-u0). The critical case tests `zeta == 1` before `zeta` is set, and the listing
         fixes $\zeta$ by position in a vector rather than by regime. Here one expression serves all regimes.
      2. **Forced vibration by convolution (2.7).** The Duhamel integral is approximated by `conv(f, g)` with
         `g = dt*exp(-zeta*wn*t).*sin(wd*t)/(m*wd)`, which is already the displacement; multiplying it by
         $\omega_n^2$ gives $u\,k/m$, which is $u/u_{st}$ only for a unit force on a unit mass, and the result
         is plotted over twice the load's duration. Here the response is exact for the tabulated load
         (@fig:sdof-excel-load:2) and in closed form for the sine (@fig:sdof-sine-duration:2).
      3. **Step response (3.3).** All three listings plot `x(1,:)` (or draw every response into
         `subplot(3,1,1)`), so only the first case is visible; the force matrix is built with two copies of
         the test row for three forces; and the response `A - B.*exp(-zeta*wn*t).*cos(wd*t-phi)` uses $t$
         instead of $t - t_0$ in the exponential and cosine, so the oscillation does not start at the
         application of the load. Here each run has its own axes and the response starts at $t_0$
         (@fig:step-forces, @fig:step-frequencies, @fig:step-damping).
      4. **Ramp response (4.3).** The printed solution is right: since $\zeta^2\omega_n^2 + \omega_d^2 =
         \omega_n^2$ it is the static solution $f_0(t - 2\zeta/\omega_n)/k$ plus a decaying oscillation. The
         listing is not: its constant `a1 = fo/(k*(zeta^2*wn^2+wd^2)^2)` divides by $k\omega_n^4$ where the
         formula has $m\omega_n^4$ (with $m = 1$ the response comes out $\omega_n^2 = 25$ times too small), its
         oscillatory term lacks the formula's division by $\omega_d$, it builds `amult1` from two rows where
         three are needed, and it overwrites `fo` inside its input loop. Here the ramp is solved in closed
         form for every $\zeta$ (@fig:ramp-rates:2, @fig:ramp-zoom).
      5. **Damped MDoF free vibration (5.7).** The listing sums the modes with the *undamped* frequencies
         $\omega_j$ in both the cosine and the sine (dividing by $\sqrt{1-\zeta_j^2}$ and by $\omega_{Dj}$
         instead of using $\omega_{Dj}$ in the argument, and omitting the $\zeta_j\omega_j q_j(0)$ term), and
         then multiplies **each degree of freedom** $i$ by $e^{-\zeta_i\omega_i t}$, the decay of mode $i$.
         Damping decays modal coordinates, not physical ones: the correct response is
         $\mathbf{u} = \sum_j\boldsymbol{\phi}_j e^{-\zeta_j\omega_j t}[q_j(0)\cos\omega_{Dj}t + (\dot{q}_j(0) +
         \zeta_j\omega_j q_j(0))\sin(\omega_{Dj}t)/\omega_{Dj}]$ (section "Free vibration by modal
         superposition"). The difference is large when the modal damping ratios differ
         (@fig:mdof-damped-ratios, where the listing's result is drawn dashed): the listing damps the first
         degree of freedom at the first mode's rate and the second at the second mode's rate, whatever the
         mode shapes, and with $\dot{\mathbf{u}}(0) = 0$ its division by $\sqrt{1-\zeta_j^2}$ makes it start
         from $u_1 = 1.028$ instead of the given 1. As printed, the response is also accumulated only in
         the branch for $C_m$, $C_k$, so modal damping ratios given at the prompt produce no response.
      6. **Universal free solver (6.1).** Its mathematics is right: with $\mathbf{a} = \mathbf{M}^{-1/2}$ the
         symmetric problem $\mathbf{a}\mathbf{K}\mathbf{a}$ gives the modes, and each modal coordinate is the
         damped free vibration from its own initial conditions, with $\omega_{Dj}$ in the argument. This
         report computes the same by modal superposition (@fig:universal-free).
      7. **Universal forced solver (6.3).** It writes the user's force strings into a MATLAB function file and
         runs it, so any text typed at the prompt is executed as code. In the generated equations the damping
         term $c_{ij}\dot{u}_j$ is written only where $k_{ij} \ne 0$, and each equation is divided by the
         diagonal mass $m_{ii}$ only (right for a diagonal $\mathbf{M}$ alone). Its damping matrix from modal
         ratios, `c = af*ct*af` with `af` $= \mathbf{M}^{1/2}$ and `ct` $= \mathrm{diag}(2\zeta_j\omega_j)$, leaves
         out the eigenvectors $\mathbf{P}$ of $\mathbf{a}\mathbf{K}\mathbf{a}$: the classical matrix is
         $\mathbf{M}^{1/2}\mathbf{P}\,\mathrm{diag}(2\zeta_j\omega_j)\,\mathbf{P}^T\mathbf{M}^{1/2}$, so the modes
         do not get the ratios asked for. Here formulas are parsed by a safe evaluator that admits only
         numbers, $t$, arithmetic and a fixed list of functions, damping models are built from the modes,
         and the response is exact for the sampled forces (@fig:universal-forced:2).
