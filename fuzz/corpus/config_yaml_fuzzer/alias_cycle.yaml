run: &r {stages: *r}
filter: &m [*m]
