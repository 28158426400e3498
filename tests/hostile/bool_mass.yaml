# expect: chapters[0].cases[0].system.m: input should be a valid number (got True)
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: true, k: 1}
        time: {end: 1, dt: 0.5}
