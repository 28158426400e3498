# expect: the character '\x07' (U+0007) is not allowed in a YAML file
title: "bell "
