//! The Python exceptions: a scenario rejected (the CLI's message), an order
//! refused, an action log that cannot be read.

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;

create_exception!(
    _core,
    ScenarioError,
    PyValueError,
    "A scenario was rejected: the message is the command line's (file, line, key)."
);
create_exception!(
    _core,
    SteerError,
    PyValueError,
    "An order (a goal, a loss) was refused by the simulation."
);
create_exception!(
    _core,
    ActionLogError,
    PyValueError,
    "An action log could not be read or flown."
);
