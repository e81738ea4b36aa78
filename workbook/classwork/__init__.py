"""Running and grading a class: exercises, key, verification, reports, gradebook."""
