# exit: 2
# args: --limit wheels=3
# expect: --limit 'wheels=3': expected NAME=VALUE
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 1}
        time: {end: 1, dt: 0.5}
