# exit: 2
# args: --templates /nonexistent-templates
# expect: --templates /nonexistent-templates: no such folder
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 1}
        time: {end: 1, dt: 0.5}
