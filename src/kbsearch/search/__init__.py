"""The object search over the KB: inspection points, the search problem as contingent
planning data, its typed actions, tours, plan cost and one planning round."""
