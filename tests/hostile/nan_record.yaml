# expect: nan.AT2, line 6: sample 5 is 'nan', not finite
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        analysis: response_spectrum
        loading: {type: ground, record: nan.AT2}
        periods: [0.5, 1.0]
        zeta: [0.05]
