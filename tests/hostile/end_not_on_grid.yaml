# expect: end - start = 1 is not a whole number of steps dt = 0.4
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 1}
        time: {end: 1, dt: 0.4}
