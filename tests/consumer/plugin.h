// The plugin's one function: the triangle count of a verified hierarchy of
// two quadrilaterals, or -1.
#ifndef POLYBLEND_CONSUMER_PLUGIN_H
#define POLYBLEND_CONSUMER_PLUGIN_H

int plugin_triangle_count();

#endif
