/* capsph: the command sph/model - defines a deck variable from one of the model's equations
   (capsph_model.h), so that no deck writes an equation of its own. */
#ifndef CAPSPH_COMMAND_SPH_MODEL_H
#define CAPSPH_COMMAND_SPH_MODEL_H

#include "command.h"

namespace LAMMPS_NS {

class CommandCapsphModel : public Command {
 public:
  CommandCapsphModel(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS

#endif
