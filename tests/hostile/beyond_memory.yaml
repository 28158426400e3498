# expect: samples x DoF summed over the study's time-history runs is
# expect: beyond the limit study_values
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: chain, masses: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1], springs: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]}
        time: {end: 1000, dt: 0.001}
        sweep: {initial.u0: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20]}
