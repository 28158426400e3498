# expect: chapters[0].cases[0].description: cross-reference @fig:b names no figure
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        description: "As @fig:b shows."
        system: {type: sdof, m: 1, k: 1}
        time: {end: 1, dt: 0.5}
