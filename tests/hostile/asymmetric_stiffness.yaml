# expect: chapters[0].cases[0].system.K: K must be symmetric
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: mdof, M: [1, 1], K: [[2, -1], [-1.5, 2]]}
        time: {end: 1, dt: 0.5}
