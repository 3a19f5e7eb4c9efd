/* A C user of the installed library: built by tests/test_c_install.py with nothing but
 * `pkg-config --cflags --libs symrep`. Prints M(q) at q = (0.3, -0.4), then one line per status
 * code 0..7 from symrep_status_string (7 is not a status, to show the fallback). */
#include <stdio.h>

#include "scara.h"

int main(void)
{
    const double q[2] = {0.3, -0.4};
    double M[4];
    int status = scara_mass_matrix(q, M);
    int code;
    if (status != SYMREP_OK) {
        fprintf(stderr, "%s\n", symrep_status_string(status));
        return 1;
    }
    printf("%.17g %.17g %.17g %.17g\n", M[0], M[1], M[2], M[3]);
    for (code = 0; code <= 7; ++code) {
        printf("%s\n", symrep_status_string(code));
    }
    return 0;
}
