# expect: /dev/zero: not a regular file
# expect: chapters[0].cases[0].loading.record
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        analysis: response_spectrum
        loading: {type: ground, record: /dev/zero}
        periods: [0.5, 1.0]
        zeta: [0.05]
