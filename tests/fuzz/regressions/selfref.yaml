title: &a [*a]
