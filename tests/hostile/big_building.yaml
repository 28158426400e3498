# expect: the number of degrees of freedom is 20,000, beyond the limit dof = 2,000
# expect: chapters[0].cases[0].system
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: shear_building, masses: @MASSES@, stiffnesses: @MASSES@}
        time: {end: 1, dt: 0.5}
