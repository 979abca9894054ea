%YAML:1.
 s:d
_d
-