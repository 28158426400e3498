# validate: no
# expect: chapters[0].cases[0]: the energy of the response overflows double precision
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 100}
        initial: {u0: 1.0e+300}
        time: {end: 1, dt: 0.01}
