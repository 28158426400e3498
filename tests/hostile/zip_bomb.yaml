# expect: bomb.xlsx: the workbook's inflated size is
# expect: beyond the limit inflated_bytes
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 1}
        loading: {type: table, file: bomb.xlsx}
        time: {end: 1, dt: 0.5}
