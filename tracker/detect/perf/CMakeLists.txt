# The detection benchmark lives in bench/detect/ (it needs the synthetic camera).
