# expect: chapters[0].cases[1].id: run id 'a-1' is already the id of run 1 of the swept case 'a'
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 1}
        time: {end: 1, dt: 0.5}
        sweep: {system.zeta: [0, 0.1]}
      - id: a-1
        title: B
        system: {type: sdof, m: 1, k: 1}
        time: {end: 1, dt: 0.5}
