# expect: chapters[0].cases[0].description: math
# expect: cannot be converted to MathML
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        description: "The root $\\frac{1}{$ is wrong."
        system: {type: sdof, m: 1, k: 1}
        time: {end: 1, dt: 0.5}
