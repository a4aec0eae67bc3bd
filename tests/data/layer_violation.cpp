// A numerical-core file that breaks the layering: check_layer must reject it.
#include "mrmps/numerics/particles.hpp"
#include "mrmps/solver/ppe.hpp"
