# expect: chapters[0].cases[0].checks[0].quantity: no quantity 'w' in this run's data
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 1}
        time: {end: 1, dt: 0.5}
        checks:
          - {quantity: w, at: [0.5], expected: [1], tolerance: 0.1, source: Chopra}
