#pragma once
#define USVTRACK_CONCAT_INNER(a, b) a##b
#define USVTRACK_CONCAT(a, b) USVTRACK_CONCAT_INNER(a, b)
