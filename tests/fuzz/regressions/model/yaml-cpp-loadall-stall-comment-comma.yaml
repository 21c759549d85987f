schema_ver).
# [Ar
, n+m), (h+m, k+h), (h+m, n+m).
# [Ar
